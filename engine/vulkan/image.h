#pragma once
// A 2D VkImage (optimal tiling, one sample) with a whole-image view, memory sub-allocated from the
// Context's Allocator (move-only RAII). Created in layout UNDEFINED. The view is null when the
// usage allows no view (transfer-only images).
#include "engine/vulkan/allocator.h"
#include "engine/vulkan/handle.h"

#include <cstdint>

#include <vulkan/vulkan.h>

namespace ramus::engine {

class Context;

struct ImageCreateInfo {
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkExtent2D extent{0, 0};
    VkImageUsageFlags usage = 0;
    std::uint32_t mip_levels = 1;
    std::uint32_t array_layers = 1;
    /// 0: derived from the format (COLOR, DEPTH or DEPTH|STENCIL).
    VkImageAspectFlags aspect = 0;
};

class Image {
public:
    Image() = default;
    /// Throws Error for a zero extent or an extent beyond the device's maxImageDimension2D.
    Image(Context& context, const ImageCreateInfo& info);
    Image(Image&& other) noexcept;
    Image& operator=(Image&& other) noexcept;
    Image(const Image&) = delete;
    Image& operator=(const Image&) = delete;
    ~Image();

    VkImage handle() const noexcept { return image_.get(); }
    VkImageView view() const noexcept { return view_.get(); }
    VkFormat format() const noexcept { return format_; }
    VkExtent2D extent() const noexcept { return extent_; }
    VkImageAspectFlags aspect() const noexcept { return aspect_; }
    std::uint32_t mip_levels() const noexcept { return mip_levels_; }
    std::uint32_t array_layers() const noexcept { return array_layers_; }
    const Allocation& allocation() const noexcept { return allocation_; }
    explicit operator bool() const noexcept { return static_cast<bool>(image_); }

private:
    void release() noexcept;

    Allocator* allocator_ = nullptr;
    UniqueImage image_;
    UniqueImageView view_;
    Allocation allocation_;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    VkExtent2D extent_{0, 0};
    VkImageAspectFlags aspect_ = 0;
    std::uint32_t mip_levels_ = 1;
    std::uint32_t array_layers_ = 1;
};

/// The aspect of a whole image of this format (COLOR, DEPTH, DEPTH|STENCIL).
VkImageAspectFlags image_aspect_of(VkFormat format) noexcept;
/// Bytes per texel of the uncompressed colour/depth formats the engine uses (0 if unknown).
std::uint32_t format_texel_size(VkFormat format) noexcept;

} // namespace ramus::engine
