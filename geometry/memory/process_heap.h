#pragma once
// The heap settings that make the pipeline fast in a fresh process. On these machines the first
// touch of memory costs ~1.7 ms per MiB (../shared/SOLVERS.md); glibc's defaults hand large freed
// blocks back to the kernel, so each factorization and solver temporary faults in anew. One
// place for the CLI (`ramus param`, `bench`, `batch`) and the Python module.
#include <cstddef>
#include <filesystem>

namespace ramus::geometry {

/// What the parameterize pipeline touches at its peak, per triangle (factorizations, operators,
/// temporaries: measured 1–2 KiB; ../shared/SOLVERS.md).
inline constexpr std::size_t kPipelineHeapBytesPerTriangle = 2048;
/// The most prepare_process_heap reserves, however large the mesh.
inline constexpr std::size_t kMaxHeapReservation = std::size_t{4} << 30;

/// Process-wide: keeps freed memory in the process (no trimming, large blocks from the heap, one
/// malloc arena for all threads) and asks for transparent huge pages on `expected_bytes` of heap
/// (grown once, advised, freed to the heap: no resident memory until used). Call before the big
/// allocations; calling it again is cheap (the heap is already grown). 0 = only the malloc
/// settings. A process that calls it keeps its peak heap for reuse instead of returning it to the
/// system.
void prepare_process_heap(std::size_t expected_bytes);

/// The reservation for a mesh of `triangles` triangles (capped at kMaxHeapReservation).
[[nodiscard]] std::size_t pipeline_heap_bytes(std::size_t triangles);
/// The reservation for a mesh file, from its size before it is read: pipeline_heap_bytes of
/// the triangles a binary PLY of that size holds (~19 B each: 13 B of face, 6 B of its share of
/// the vertices). 0 when the size cannot be read.
[[nodiscard]] std::size_t mesh_file_heap_bytes(const std::filesystem::path& mesh);

} // namespace ramus::geometry
