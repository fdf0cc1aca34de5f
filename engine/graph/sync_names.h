#pragma once
// Short names of synchronization2 flags, layouts and formats for plan listings, graphviz labels
// and error messages: the Vulkan enumerator without its VK_ prefix and _BIT suffix, e.g.
// "COMPUTE_SHADER", "SHADER_STORAGE_WRITE", "SHADER_READ_ONLY_OPTIMAL", "R32_UINT".
#include <string>

#include <vulkan/vulkan.h>

namespace ramus::engine {

/// Set bits joined by '|' in ascending bit order; "NONE" for 0; unknown bits as hex.
std::string stage_flags_name(VkPipelineStageFlags2 stages);
std::string access_flags_name(VkAccessFlags2 access);
std::string image_layout_name(VkImageLayout layout);
std::string format_name(VkFormat format);

} // namespace ramus::engine
