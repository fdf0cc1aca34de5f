#pragma once
// Small synchronization2 helpers for code that records outside the render graph (uploads,
// readbacks, tests). Inside the graph, barriers are planned by engine/graph/.
#include <vulkan/vulkan.h>

namespace ramus::engine {

struct ImageTransition {
    VkImage image = VK_NULL_HANDLE;
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
    VkImageLayout old_layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImageLayout new_layout = VK_IMAGE_LAYOUT_GENERAL;
    VkPipelineStageFlags2 src_stages = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkAccessFlags2 src_access = VK_ACCESS_2_MEMORY_WRITE_BIT;
    VkPipelineStageFlags2 dst_stages = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkAccessFlags2 dst_access = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
};

/// One image memory barrier over all mips and layers.
void cmd_transition(VkCommandBuffer cmd, const ImageTransition& t);
/// A global memory barrier.
void cmd_memory_barrier(VkCommandBuffer cmd, VkPipelineStageFlags2 src_stages,
                        VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stages,
                        VkAccessFlags2 dst_access);

} // namespace ramus::engine
