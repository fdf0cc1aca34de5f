#pragma once
// Staging uploads and readbacks. Each call records into a one-shot command buffer and waits for
// it (Context::submit_once), so they are for set-up and result retrieval, not per-frame work.
// Host-visible destinations are still written through a staging copy so the call is ordered
// after earlier GPU work on the same resource.
#include "engine/vulkan/buffer.h"
#include "engine/vulkan/image.h"

#include <cstddef>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

namespace ramus::engine {

class Context;

/// Copies bytes into dst at offset (dst needs TRANSFER_DST usage; throws Error when out of range).
void upload_buffer(Context& context, const Buffer& dst, std::span<const std::byte> bytes,
                   VkDeviceSize offset = 0);

/// A device-local buffer holding `bytes` (usage | TRANSFER_DST).
Buffer create_device_buffer(Context& context, std::span<const std::byte> bytes,
                            VkBufferUsageFlags usage);

/// Reads size bytes (VK_WHOLE_SIZE: to the end) of src from offset (src needs TRANSFER_SRC usage).
std::vector<std::byte> read_buffer(Context& context, const Buffer& src, VkDeviceSize offset = 0,
                                   VkDeviceSize size = VK_WHOLE_SIZE);

/// Uploads tightly packed texels of mip 0, layer 0 (width*height*texel bytes; image needs
/// TRANSFER_DST usage) and leaves the image in final_layout.
void upload_image(Context& context, const Image& dst, std::span<const std::byte> texels,
                  VkImageLayout final_layout);

/// Reads mip 0, layer 0 of an image currently in `layout` (image needs TRANSFER_SRC usage) as
/// tightly packed rows, top row first; the image is returned to `layout`. For depth/stencil
/// formats the depth aspect is read.
std::vector<std::byte> read_image(Context& context, const Image& src, VkImageLayout layout);

/// Records the copy of mip 0, layer 0 of `image` (in TRANSFER_SRC_OPTIMAL) into `buffer` at
/// offset 0 as tightly packed rows; for use inside a recorded frame (the graph's readback pass).
void cmd_copy_image_to_buffer(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect,
                              VkExtent2D extent, VkBuffer buffer);

} // namespace ramus::engine
