#pragma once
// Descriptions of render-graph resources: transient images/buffers the graph owns (created
// through the GraphBackend at compile(), usage derived from the declared accesses) and imported
// images/buffers it only borrows (a swapchain image, a readback target). Whole-resource
// granularity: one mip level and one layer are the common case; barriers cover all of them.
#include <cstdint>

#include <vulkan/vulkan.h>

namespace ramus::engine {

/// How a transient image's extent is derived.
enum class SizeMode {
    FrameRelative, ///< extent = max(1, ceil(frame extent * scale)); re-created on resize
    Absolute,      ///< extent as given; kept across resizes
};

/// A transient image. format must not be VK_FORMAT_UNDEFINED; scale in (0, 16]; an absolute
/// extent must be non-zero. Usage is the union of the accesses declared on it plus extra_usage.
struct ImageDesc {
    VkFormat format = VK_FORMAT_UNDEFINED;
    SizeMode size_mode = SizeMode::FrameRelative;
    float scale_x = 1.0f;    ///< FrameRelative only
    float scale_y = 1.0f;    ///< FrameRelative only
    VkExtent2D extent{0, 0}; ///< Absolute only
    std::uint32_t mip_levels = 1;
    std::uint32_t array_layers = 1;
    VkImageUsageFlags extra_usage = 0; ///< e.g. TRANSFER_SRC for a debug dump outside the graph

    static ImageDesc frame_relative(VkFormat format, float scale = 1.0f) {
        ImageDesc d;
        d.format = format;
        d.scale_x = scale;
        d.scale_y = scale;
        return d;
    }
    static ImageDesc absolute(VkFormat format, VkExtent2D extent) {
        ImageDesc d;
        d.format = format;
        d.size_mode = SizeMode::Absolute;
        d.extent = extent;
        return d;
    }
};

/// A transient buffer of size + bytes_per_pixel * frame width * frame height bytes (> 0). With
/// bytes_per_pixel > 0 it is resolution-dependent and re-created on resize.
struct BufferDesc {
    VkDeviceSize size = 0;
    VkDeviceSize bytes_per_pixel = 0;
    VkBufferUsageFlags extra_usage = 0;
};

/// The synchronization state of an imported resource at the frame boundary: at the start of
/// execute() it is in `initial`; after the last pass the graph records a barrier into `final`
/// (skipped when final.stages is NONE and the layout does not change; final.layout UNDEFINED
/// keeps the last pass's layout). initial.access with write bits means "wait for and make
/// available that write"; without, initial.stages are reads to wait for. When frames are
/// recorded back to back without a fence between them, initial must name the previous frame's
/// last write of the resource (e.g. TRANSFER / TRANSFER_WRITE for a readback target).
struct ResourceState {
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED; ///< images only; UNDEFINED discards
    VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 access = VK_ACCESS_2_NONE; ///< initial: writes to make available; final: dst
};

/// A borrowed image (lifetime not transferred). image and view must be valid while the graph
/// executes; the usage flags must cover the accesses declared (not checked by the graph).
struct ImportedImage {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkExtent2D extent{0, 0};
    std::uint32_t mip_levels = 1;
    std::uint32_t array_layers = 1;
    ResourceState initial{};
    ResourceState final{};
};

/// A borrowed buffer (lifetime not transferred); barriers cover the whole size.
struct ImportedBuffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceSize size = 0;
    ResourceState initial{};
    ResourceState final{};
};

} // namespace ramus::engine
