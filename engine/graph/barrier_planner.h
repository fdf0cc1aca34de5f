#pragma once
// Internal to the render graph: the synchronization state of one physical resource and the
// barrier each next access needs (see the "Barriers" paragraph of render_graph.h).
#include <utility>
#include <vector>

#include <vulkan/vulkan.h>

#include "engine/graph/graph_access.h"
#include "engine/graph/graph_resources.h"

namespace ramus::engine::detail {

struct SyncState {
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    /// Stages of the last write (or layout transition) that later accesses must wait for.
    VkPipelineStageFlags2 write_stages = VK_PIPELINE_STAGE_2_NONE;
    /// Access bits of that write still to be made available (repeated for every new scope).
    VkAccessFlags2 write_access = VK_ACCESS_2_NONE;
    /// Stages that read since the last write (write-after-read needs to wait for them).
    VkPipelineStageFlags2 read_stages = VK_PIPELINE_STAGE_2_NONE;
    /// (stages, access) scopes the last write has been made visible to.
    std::vector<std::pair<VkPipelineStageFlags2, VkAccessFlags2>> visible;
};

enum class SyncKind { None, Image, Buffer, Execution };

/// A planned barrier for one resource; Image barriers may have old_layout == new_layout.
struct SyncBarrier {
    SyncKind kind = SyncKind::None;
    VkPipelineStageFlags2 src_stages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 src_access = VK_ACCESS_2_NONE;
    VkPipelineStageFlags2 dst_stages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 dst_access = VK_ACCESS_2_NONE;
    VkImageLayout old_layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImageLayout new_layout = VK_IMAGE_LAYOUT_UNDEFINED;
};

/// The write bits of an access mask (SHADER_WRITE, COLOR_ATTACHMENT_WRITE, ...).
VkAccessFlags2 write_bits(VkAccessFlags2 access) noexcept;

/// The state of an imported resource at the start of the frame.
SyncState imported_state(const ResourceState& initial);

/// Plans the barrier before an access and advances the state. discard: the content is not
/// needed (first use of a transient in the frame): images transition from UNDEFINED. read_scope
/// (reads only; null: info): the union of this read and the reads that follow it in the same
/// layout before the next write, so that one barrier makes the write visible to all of them.
SyncBarrier plan_access(SyncState& state, const AccessInfo& info, bool is_image, bool is_write,
                        bool discard, const AccessInfo* read_scope = nullptr);

/// Plans the barrier after the last pass that puts an import into its final state.
SyncBarrier plan_final(SyncState& state, const ResourceState& final, bool is_image);

} // namespace ramus::engine::detail
