#include "engine/vulkan/transfer.h"

#include "engine/core/error.h"
#include "engine/vulkan/barriers.h"
#include "engine/vulkan/context.h"

#include <cstring>

namespace ramus::engine {
namespace {

VkDeviceSize image_bytes(const Image& image) {
    const std::uint32_t texel = format_texel_size(image.format());
    if (texel == 0) {
        throw Error("unsupported image format for transfer");
    }
    return VkDeviceSize{image.extent().width} * image.extent().height * texel;
}

VkImageAspectFlags transfer_aspect(const Image& image) {
    // Copies address one aspect; depth/stencil images are read through their depth aspect.
    if (image.aspect() & VK_IMAGE_ASPECT_DEPTH_BIT) {
        return VK_IMAGE_ASPECT_DEPTH_BIT;
    }
    return image.aspect();
}

VkBufferImageCopy whole_image_copy(VkImageAspectFlags aspect, VkExtent2D extent) {
    VkBufferImageCopy region{};
    region.imageSubresource = {aspect, 0, 0, 1};
    region.imageExtent = {extent.width, extent.height, 1};
    return region;
}

} // namespace

void upload_buffer(Context& context, const Buffer& dst, std::span<const std::byte> bytes,
                   VkDeviceSize offset) {
    if (bytes.empty()) {
        return;
    }
    if (offset > dst.size() || bytes.size() > dst.size() - offset) {
        throw Error("buffer upload out of range");
    }
    Buffer staging(context, bytes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUsage::Upload);
    staging.write(bytes);
    context.submit_once([&](VkCommandBuffer cmd) {
        const VkBufferCopy region{0, offset, bytes.size()};
        vkCmdCopyBuffer(cmd, staging.handle(), dst.handle(), 1, &region);
        cmd_memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                           VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT);
    });
}

Buffer create_device_buffer(Context& context, std::span<const std::byte> bytes,
                            VkBufferUsageFlags usage) {
    Buffer buffer(context, bytes.size(), usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                  MemoryUsage::DeviceLocal);
    upload_buffer(context, buffer, bytes);
    return buffer;
}

std::vector<std::byte> read_buffer(Context& context, const Buffer& src, VkDeviceSize offset,
                                   VkDeviceSize size) {
    if (offset > src.size()) {
        throw Error("buffer read out of range");
    }
    if (size == VK_WHOLE_SIZE) {
        size = src.size() - offset;
    }
    if (size > src.size() - offset) {
        throw Error("buffer read out of range");
    }
    std::vector<std::byte> out(size);
    if (size == 0) {
        return out;
    }
    Buffer staging(context, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback);
    context.submit_once([&](VkCommandBuffer cmd) {
        cmd_memory_barrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT,
                           VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
        const VkBufferCopy region{offset, 0, size};
        vkCmdCopyBuffer(cmd, src.handle(), staging.handle(), 1, &region);
        cmd_memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                           VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    });
    std::memcpy(out.data(), staging.mapped(), size);
    return out;
}

void upload_image(Context& context, const Image& dst, std::span<const std::byte> texels,
                  VkImageLayout final_layout) {
    const VkDeviceSize bytes = image_bytes(dst);
    if (texels.size() != bytes) {
        throw Error("image upload of " + std::to_string(texels.size()) + " bytes, expected " +
                    std::to_string(bytes));
    }
    Buffer staging(context, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUsage::Upload);
    staging.write(texels);
    const VkImageAspectFlags aspect = transfer_aspect(dst);
    context.submit_once([&](VkCommandBuffer cmd) {
        cmd_transition(cmd, {dst.handle(), dst.aspect(), VK_IMAGE_LAYOUT_UNDEFINED,
                             VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE,
                             VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COPY_BIT,
                             VK_ACCESS_2_TRANSFER_WRITE_BIT});
        const VkBufferImageCopy region = whole_image_copy(aspect, dst.extent());
        vkCmdCopyBufferToImage(cmd, staging.handle(), dst.handle(),
                               VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
        cmd_transition(cmd, {dst.handle(), dst.aspect(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                             final_layout, VK_PIPELINE_STAGE_2_COPY_BIT,
                             VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                             VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT});
    });
}

std::vector<std::byte> read_image(Context& context, const Image& src, VkImageLayout layout) {
    const VkDeviceSize bytes = image_bytes(src);
    Buffer staging(context, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback);
    const VkImageAspectFlags aspect = transfer_aspect(src);
    context.submit_once([&](VkCommandBuffer cmd) {
        cmd_transition(cmd,
                       {src.handle(), src.aspect(), layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                        VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT,
                        VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
        cmd_copy_image_to_buffer(cmd, src.handle(), aspect, src.extent(), staging.handle());
        if (layout != VK_IMAGE_LAYOUT_UNDEFINED) {
            cmd_transition(cmd, {src.handle(), src.aspect(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                 layout, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE,
                                 VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                                 VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT});
        }
        cmd_memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                           VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    });
    std::vector<std::byte> out(bytes);
    std::memcpy(out.data(), staging.mapped(), bytes);
    return out;
}

void cmd_copy_image_to_buffer(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect,
                              VkExtent2D extent, VkBuffer buffer) {
    const VkBufferImageCopy region = whole_image_copy(aspect, extent);
    vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer, 1, &region);
}

} // namespace ramus::engine
