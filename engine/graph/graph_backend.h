#pragma once
// GraphBackend: how the render graph obtains physical Vulkan resources and records barriers.
// The Vulkan implementation lives in engine/vulkan/graph_backend.* (engine helper); tests use a
// fake that hands out non-null dummy handles and records the calls (no GPU).
//
// Lifetime contract: the graph calls destroy_*() for a resource it no longer needs at the end of
// compile() (e.g. resolution-dependent images after a resize) and from its destructor. The GPU may
// still be using it from an earlier submission: the backend defers destruction (deletion queue)
// or the caller waits for the device before compile()/destruction.
#include <cstdint>
#include <string>

#include <vulkan/vulkan.h>

namespace ramus::engine {

/// A physical image to create: 2D, optimal tiling, one sample, exclusive sharing, initial layout
/// UNDEFINED, a view of the whole image (type 2D, or 2D_ARRAY when array_layers > 1) with aspect;
/// no view (VK_NULL_HANDLE) when the usage allows none (transfer-only images).
struct PhysicalImageDesc {
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkExtent2D extent{0, 0};
    std::uint32_t mip_levels = 1;
    std::uint32_t array_layers = 1;
    VkImageUsageFlags usage = 0;
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
    std::string debug_name; ///< the logical resource name(s), for VK_EXT_debug_utils

    friend bool operator==(const PhysicalImageDesc& a, const PhysicalImageDesc& b) {
        return a.format == b.format && a.extent.width == b.extent.width &&
               a.extent.height == b.extent.height && a.mip_levels == b.mip_levels &&
               a.array_layers == b.array_layers && a.usage == b.usage && a.aspect == b.aspect;
    }
};

/// What the backend created. memory_bytes is the device memory the image occupies (for the
/// graph's transient-memory figure; 0 if unknown).
struct PhysicalImage {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkDeviceSize memory_bytes = 0;
    std::uint64_t backend_id = 0; ///< free for the backend (e.g. an allocation index)
};

/// A physical buffer to create: exclusive sharing, device-local memory.
struct PhysicalBufferDesc {
    VkDeviceSize size = 0;
    VkBufferUsageFlags usage = 0;
    std::string debug_name;

    friend bool operator==(const PhysicalBufferDesc& a, const PhysicalBufferDesc& b) {
        return a.size == b.size && a.usage == b.usage;
    }
};

struct PhysicalBuffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceSize memory_bytes = 0;
    std::uint64_t backend_id = 0;
};

/// Device memory the backend allocated for aliased transient images (see supports_aliasing()).
struct GraphMemory {
    VkDeviceMemory memory = VK_NULL_HANDLE; ///< informative (the fake backend's is a dummy)
    VkDeviceSize size = 0;
    std::uint64_t backend_id = 0;
};

/// Abstract provider of physical resources. create_* must return non-null handles or throw
/// (engine::VulkanError / engine::Error); destroy_* receives exactly what create_* returned.
class GraphBackend {
public:
    virtual ~GraphBackend() = default;

    virtual PhysicalImage create_image(const PhysicalImageDesc& desc) = 0;
    virtual void destroy_image(const PhysicalImage& image) = 0;
    virtual PhysicalBuffer create_buffer(const PhysicalBufferDesc& desc) = 0;
    virtual void destroy_buffer(const PhysicalBuffer& buffer) = 0;

    // --- Optional memory aliasing (added after the first version; the defaults disable it) ---
    // With supports_aliasing() true, the graph puts transient images whose lifetimes in the frame
    // do not overlap into one allocation (at offset 0) and plans the aliasing barriers.

    virtual bool supports_aliasing() const { return false; }
    /// The memory requirements of an image created from desc (vkGetImageMemoryRequirements).
    virtual VkMemoryRequirements image_memory_requirements(const PhysicalImageDesc& desc);
    /// Device-local memory of requirements.size bytes of a type in memoryTypeBits.
    virtual GraphMemory allocate_memory(const VkMemoryRequirements& requirements);
    /// Frees memory after the graph destroyed every image created in it.
    virtual void free_memory(const GraphMemory& memory);
    /// An image (and view of the whole image) bound to memory at offset; the graph destroys it
    /// with destroy_image(), which must then leave the memory allocated.
    virtual PhysicalImage create_aliased_image(const PhysicalImageDesc& desc,
                                               const GraphMemory& memory, VkDeviceSize offset);

    /// Records one barrier batch. The default calls vkCmdPipelineBarrier2 (Vulkan 1.3 core);
    /// tests override it to capture barriers without a device.
    virtual void cmd_pipeline_barrier(VkCommandBuffer cmd, const VkDependencyInfo& dependency);
};

} // namespace ramus::engine
