#include "engine/graph/barrier_planner.h"

namespace ramus::engine::detail {

namespace {

bool is_visible(const SyncState& state, VkPipelineStageFlags2 stages, VkAccessFlags2 access) {
    // Visibility holds per (stage, access) pair of one barrier's destination scope, so a scope
    // counts as covered only when a single earlier scope contains it.
    for (const auto& [s, a] : state.visible) {
        if ((stages & ~s) == 0 && (access & ~a) == 0) {
            return true;
        }
    }
    return false;
}

} // namespace

VkAccessFlags2 write_bits(VkAccessFlags2 access) noexcept {
    constexpr VkAccessFlags2 kWrites =
        VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
        VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT |
        VK_ACCESS_2_HOST_WRITE_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT |
        VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
    return access & kWrites;
}

SyncState imported_state(const ResourceState& initial) {
    SyncState s;
    s.layout = initial.layout;
    const VkAccessFlags2 writes = write_bits(initial.access);
    if (writes != 0) {
        s.write_stages = initial.stages;
        s.write_access = writes;
    } else {
        s.read_stages = initial.stages;
    }
    return s;
}

SyncBarrier plan_access(SyncState& state, const AccessInfo& info, bool is_image, bool is_write,
                        bool discard, const AccessInfo* read_scope) {
    // A read's barrier serves the whole run of reads that follow it in the same layout.
    const AccessInfo& scope = (read_scope != nullptr && !is_write) ? *read_scope : info;
    SyncBarrier b;
    b.dst_stages = scope.stages;
    b.dst_access = scope.access;
    const bool layout_change = is_image && (discard || state.layout != info.layout);
    if (layout_change) {
        // A layout transition is a write: it waits for every earlier access and makes the last
        // write available before rewriting the memory.
        b.kind = SyncKind::Image;
        b.src_stages = state.write_stages | state.read_stages;
        b.src_access = state.write_access;
        b.old_layout = discard ? VK_IMAGE_LAYOUT_UNDEFINED : state.layout;
        b.new_layout = info.layout;
        state.layout = info.layout;
        if (is_write) {
            state.write_stages = info.stages;
            state.write_access = info.write_access;
            state.read_stages = VK_PIPELINE_STAGE_2_NONE;
            state.visible.clear();
        } else {
            // Earlier writes were made available by this barrier; later readers in other stages
            // wait for the transition (at the reader's stages) and the original writers.
            state.write_stages |= scope.stages;
            state.read_stages = info.stages;
            state.visible.assign(1, {scope.stages, scope.access});
        }
        return b;
    }
    if (is_image) {
        b.old_layout = state.layout;
        b.new_layout = state.layout;
    }
    if (is_write) {
        const VkPipelineStageFlags2 wait = state.write_stages | state.read_stages;
        if (state.write_access != 0) {
            // Write-after-write: a memory dependency orders the two writes.
            b.kind = is_image ? SyncKind::Image : SyncKind::Buffer;
            b.src_stages = wait;
            b.src_access = state.write_access;
        } else if (wait != 0) {
            // Write-after-read: an execution dependency is enough.
            b.kind = SyncKind::Execution;
            b.src_stages = wait;
            b.dst_access = VK_ACCESS_2_NONE;
        }
        state.write_stages = info.stages;
        state.write_access = info.write_access;
        state.read_stages = VK_PIPELINE_STAGE_2_NONE;
        state.visible.clear();
        return b;
    }
    // Read: read-after-write needs the write made visible to this scope (once per scope).
    if (state.write_stages != 0 && !is_visible(state, info.stages, info.access)) {
        b.kind = is_image ? SyncKind::Image : SyncKind::Buffer;
        b.src_stages = state.write_stages;
        b.src_access = state.write_access;
        state.visible.emplace_back(scope.stages, scope.access);
    }
    state.read_stages |= info.stages;
    return b;
}

SyncBarrier plan_final(SyncState& state, const ResourceState& final, bool is_image) {
    SyncBarrier b;
    const VkPipelineStageFlags2 wait = state.write_stages | state.read_stages;
    const bool layout_change =
        is_image && final.layout != VK_IMAGE_LAYOUT_UNDEFINED && final.layout != state.layout;
    if (layout_change) {
        b.kind = SyncKind::Image;
        b.old_layout = state.layout;
        b.new_layout = final.layout;
    } else if (final.stages != 0 && wait != 0 &&
               (state.write_access != 0 || write_bits(final.access) != 0)) {
        // The outside user needs this frame's writes (or must not overwrite its reads early).
        b.kind = is_image ? SyncKind::Image : SyncKind::Buffer;
        b.old_layout = state.layout;
        b.new_layout = state.layout;
    } else {
        return b;
    }
    b.src_stages = wait;
    b.src_access = state.write_access;
    b.dst_stages = final.stages;
    b.dst_access = final.access;
    if (layout_change) {
        state.layout = final.layout;
    }
    return b;
}

} // namespace ramus::engine::detail
