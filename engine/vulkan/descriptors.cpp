#include "engine/vulkan/descriptors.h"

#include "engine/core/error.h"
#include "engine/vulkan/context.h"

namespace ramus::engine {

DescriptorLayoutBuilder& DescriptorLayoutBuilder::binding(std::uint32_t binding,
                                                          VkDescriptorType type,
                                                          VkShaderStageFlags stages,
                                                          std::uint32_t count) {
    bindings_.push_back({binding, type, count, stages, nullptr});
    return *this;
}

UniqueDescriptorSetLayout DescriptorLayoutBuilder::build(Context& context) const {
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.bindingCount = static_cast<std::uint32_t>(bindings_.size());
    info.pBindings = bindings_.data();
    VkDescriptorSetLayout layout = VK_NULL_HANDLE;
    RAMUS_VK_CHECK(vkCreateDescriptorSetLayout(context.device(), &info, nullptr, &layout));
    return UniqueDescriptorSetLayout(context.device(), layout);
}

DescriptorPool::DescriptorPool(Context& context, std::uint32_t max_sets,
                               const std::vector<VkDescriptorPoolSize>& sizes) {
    VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    info.maxSets = max_sets;
    info.poolSizeCount = static_cast<std::uint32_t>(sizes.size());
    info.pPoolSizes = sizes.data();
    VkDescriptorPool pool = VK_NULL_HANDLE;
    RAMUS_VK_CHECK(vkCreateDescriptorPool(context.device(), &info, nullptr, &pool));
    pool_ = UniqueDescriptorPool(context.device(), pool);
}

VkDescriptorSet DescriptorPool::allocate(VkDescriptorSetLayout layout) {
    VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    info.descriptorPool = pool_.get();
    info.descriptorSetCount = 1;
    info.pSetLayouts = &layout;
    VkDescriptorSet set = VK_NULL_HANDLE;
    RAMUS_VK_CHECK(vkAllocateDescriptorSets(pool_.device(), &info, &set));
    return set;
}

void DescriptorPool::reset() {
    RAMUS_VK_CHECK(vkResetDescriptorPool(pool_.device(), pool_.get(), 0));
}

DescriptorWriter& DescriptorWriter::storage_image(std::uint32_t binding, VkImageView view,
                                                  VkImageLayout layout) {
    images_.push_back({VK_NULL_HANDLE, view, layout});
    writes_.push_back({binding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, images_.size() - 1});
    return *this;
}
DescriptorWriter& DescriptorWriter::sampled_image(std::uint32_t binding, VkImageView view,
                                                  VkSampler sampler, VkImageLayout layout) {
    images_.push_back({sampler, view, layout});
    writes_.push_back({binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, images_.size() - 1});
    return *this;
}
DescriptorWriter& DescriptorWriter::storage_buffer(std::uint32_t binding, VkBuffer buffer,
                                                   VkDeviceSize offset, VkDeviceSize range) {
    buffers_.push_back({buffer, offset, range});
    writes_.push_back({binding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, buffers_.size() - 1});
    return *this;
}
DescriptorWriter& DescriptorWriter::uniform_buffer(std::uint32_t binding, VkBuffer buffer,
                                                   VkDeviceSize offset, VkDeviceSize range) {
    buffers_.push_back({buffer, offset, range});
    writes_.push_back({binding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, buffers_.size() - 1});
    return *this;
}

void DescriptorWriter::update(Context& context, VkDescriptorSet set) const {
    std::vector<VkWriteDescriptorSet> writes;
    for (const Write& w : writes_) {
        VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        write.dstSet = set;
        write.dstBinding = w.binding;
        write.descriptorCount = 1;
        write.descriptorType = w.type;
        if (w.type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER ||
            w.type == VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER) {
            write.pBufferInfo = &buffers_[w.info];
        } else {
            write.pImageInfo = &images_[w.info];
        }
        writes.push_back(write);
    }
    vkUpdateDescriptorSets(context.device(), static_cast<std::uint32_t>(writes.size()),
                           writes.data(), 0, nullptr);
}

} // namespace ramus::engine
