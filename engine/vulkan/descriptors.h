#pragma once
// Descriptor set layouts, pools and writes (plain descriptor sets: lavapipe has no descriptor
// indexing, so no bindless arrays).
//
//   UniqueDescriptorSetLayout layout = DescriptorLayoutBuilder()
//       .binding(0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT).build(context);
//   DescriptorPool pool(context, 4, {{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 8}});
//   VkDescriptorSet set = pool.allocate(layout.get());
//   DescriptorWriter().storage_image(0, view).update(context, set);
#include "engine/vulkan/handle.h"

#include <cstdint>
#include <deque>
#include <vector>

#include <vulkan/vulkan.h>

namespace ramus::engine {

class Context;

class DescriptorLayoutBuilder {
public:
    DescriptorLayoutBuilder& binding(std::uint32_t binding, VkDescriptorType type,
                                     VkShaderStageFlags stages, std::uint32_t count = 1);
    UniqueDescriptorSetLayout build(Context& context) const;

private:
    std::vector<VkDescriptorSetLayoutBinding> bindings_;
};

/// A pool for up to max_sets sets; allocate() throws VulkanError when exhausted.
class DescriptorPool {
public:
    DescriptorPool() = default;
    DescriptorPool(Context& context, std::uint32_t max_sets,
                   const std::vector<VkDescriptorPoolSize>& sizes);
    VkDescriptorSet allocate(VkDescriptorSetLayout layout);
    /// Returns every set to the pool (sets allocated before become invalid).
    void reset();
    VkDescriptorPool handle() const noexcept { return pool_.get(); }

private:
    UniqueDescriptorPool pool_;
};

/// Collects descriptor writes, then applies them with vkUpdateDescriptorSets.
class DescriptorWriter {
public:
    DescriptorWriter& storage_image(std::uint32_t binding, VkImageView view,
                                    VkImageLayout layout = VK_IMAGE_LAYOUT_GENERAL);
    DescriptorWriter&
    sampled_image(std::uint32_t binding, VkImageView view, VkSampler sampler,
                  VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    DescriptorWriter& storage_buffer(std::uint32_t binding, VkBuffer buffer,
                                     VkDeviceSize offset = 0, VkDeviceSize range = VK_WHOLE_SIZE);
    DescriptorWriter& uniform_buffer(std::uint32_t binding, VkBuffer buffer,
                                     VkDeviceSize offset = 0, VkDeviceSize range = VK_WHOLE_SIZE);
    void update(Context& context, VkDescriptorSet set) const;

private:
    struct Write {
        std::uint32_t binding;
        VkDescriptorType type;
        std::size_t info; // index into images_ or buffers_
    };
    std::vector<Write> writes_;
    std::deque<VkDescriptorImageInfo> images_;
    std::deque<VkDescriptorBufferInfo> buffers_;
};

} // namespace ramus::engine
