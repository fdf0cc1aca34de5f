#include "geometry/memory/process_heap.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <malloc.h>
#include <sys/mman.h>

namespace ramus::geometry {

void prepare_process_heap(std::size_t expected_bytes) {
    // Every block from the brk heap (glibc caps M_MMAP_THRESHOLD at 32 MiB, so mmap is turned off
    // instead) and no trimming: freed solver temporaries are reused in place instead of being
    // unmapped and faulted in again.
    mallopt(M_MMAP_MAX, 0);
    // −1: never trim (a finite threshold below the reservation would hand the whole advised
    // block back to the kernel at the free() below, and the huge pages with it).
    mallopt(M_TRIM_THRESHOLD, -1);
    // One arena for every thread: the curvature and factorization workers then allocate from the
    // prepared (huge-page, never trimmed) main heap instead of fresh mmap'd arenas that fault in
    // 4 KiB at a time. One pipeline's threads allocate rarely and in large blocks. Two pipelines
    // at once (Python threads) do contend at times (measured: their round bimodal, 0.18 or
    // 0.29 s against 0.28 s one after the other), but an arena per thread made a call alone ~7%
    // slower.
    mallopt(M_ARENA_MAX, 1);
    mallopt(M_TOP_PAD, 16 << 20);
    if (expected_bytes == 0) {
        return;
    }
    // Grow the heap once and advise the range as huge pages, then free it: the heap keeps it
    // (no trim), so later allocations land on 2 MiB pages — one fault per 2 MiB instead of per
    // 4 KiB. Untouched, it costs no resident memory.
    void* block = std::malloc(expected_bytes);
    if (block != nullptr) {
        const auto page = static_cast<std::uintptr_t>(2 << 20);
        const auto begin = (reinterpret_cast<std::uintptr_t>(block) + page - 1) & ~(page - 1);
        const auto end = (reinterpret_cast<std::uintptr_t>(block) + expected_bytes) & ~(page - 1);
        if (end > begin) {
            madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
        }
        std::free(block);
    }
}

std::size_t pipeline_heap_bytes(std::size_t triangles) {
    const std::size_t cap_triangles = kMaxHeapReservation / kPipelineHeapBytesPerTriangle;
    return std::min(triangles, cap_triangles) * kPipelineHeapBytesPerTriangle;
}

std::size_t mesh_file_heap_bytes(const std::filesystem::path& mesh) {
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(mesh, ec);
    return ec ? 0 : pipeline_heap_bytes(static_cast<std::size_t>(size / 19));
}

} // namespace ramus::geometry
