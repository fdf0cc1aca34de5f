#include "engine/vulkan/image.h"

#include "engine/core/error.h"
#include "engine/vulkan/context.h"

#include <string>
#include <utility>

namespace ramus::engine {

VkImageAspectFlags image_aspect_of(VkFormat format) noexcept {
    switch (format) {
    case VK_FORMAT_D16_UNORM:
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_X8_D24_UNORM_PACK32:
        return VK_IMAGE_ASPECT_DEPTH_BIT;
    case VK_FORMAT_D16_UNORM_S8_UINT:
    case VK_FORMAT_D24_UNORM_S8_UINT:
    case VK_FORMAT_D32_SFLOAT_S8_UINT:
        return VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
    case VK_FORMAT_S8_UINT:
        return VK_IMAGE_ASPECT_STENCIL_BIT;
    default:
        return VK_IMAGE_ASPECT_COLOR_BIT;
    }
}

std::uint32_t format_texel_size(VkFormat format) noexcept {
    switch (format) {
    case VK_FORMAT_R8_UNORM:
    case VK_FORMAT_R8_UINT:
        return 1;
    case VK_FORMAT_R16_SFLOAT:
    case VK_FORMAT_R16_UINT:
    case VK_FORMAT_D16_UNORM:
        return 2;
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SRGB:
    case VK_FORMAT_B8G8R8A8_UNORM:
    case VK_FORMAT_B8G8R8A8_SRGB:
    case VK_FORMAT_R32_SFLOAT:
    case VK_FORMAT_R32_UINT:
    case VK_FORMAT_R32_SINT:
    case VK_FORMAT_R16G16_SFLOAT:
    case VK_FORMAT_D32_SFLOAT:
        return 4;
    case VK_FORMAT_R16G16B16A16_SFLOAT:
    case VK_FORMAT_R32G32_SFLOAT:
    case VK_FORMAT_R32G32_UINT:
    case VK_FORMAT_R32G32_SINT:
        return 8;
    case VK_FORMAT_R32G32B32A32_SFLOAT:
    case VK_FORMAT_R32G32B32A32_UINT:
        return 16;
    default:
        return 0;
    }
}

Image::Image(Context& context, const ImageCreateInfo& info)
    : allocator_(&context.allocator()), format_(info.format), extent_(info.extent),
      aspect_(info.aspect ? info.aspect : image_aspect_of(info.format)),
      mip_levels_(info.mip_levels), array_layers_(info.array_layers) {
    const std::uint32_t max_side = context.properties().limits.maxImageDimension2D;
    if (info.extent.width == 0 || info.extent.height == 0) {
        throw Error("image extent must be non-zero");
    }
    if (info.extent.width > max_side || info.extent.height > max_side) {
        throw Error("image extent " + std::to_string(info.extent.width) + "x" +
                    std::to_string(info.extent.height) + " exceeds the device limit " +
                    std::to_string(max_side));
    }
    VkImageCreateInfo create{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    create.imageType = VK_IMAGE_TYPE_2D;
    create.format = info.format;
    create.extent = {info.extent.width, info.extent.height, 1};
    create.mipLevels = info.mip_levels;
    create.arrayLayers = info.array_layers;
    create.samples = VK_SAMPLE_COUNT_1_BIT;
    create.tiling = VK_IMAGE_TILING_OPTIMAL;
    create.usage = info.usage;
    create.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    create.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImage image = VK_NULL_HANDLE;
    RAMUS_VK_CHECK(vkCreateImage(context.device(), &create, nullptr, &image));
    image_ = UniqueImage(context.device(), image);
    VkMemoryRequirements requirements{};
    vkGetImageMemoryRequirements(context.device(), image, &requirements);
    allocation_ = allocator_->allocate(requirements, MemoryUsage::DeviceLocal);
    try {
        RAMUS_VK_CHECK(
            vkBindImageMemory(context.device(), image, allocation_.memory, allocation_.offset));
        // A view is only valid for view-compatible usage (transfer-only images get none).
        constexpr VkImageUsageFlags view_usage =
            VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
            VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT |
            VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT;
        if (!(info.usage & view_usage)) {
            return;
        }
        VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        view.image = image;
        view.viewType = info.array_layers > 1 ? VK_IMAGE_VIEW_TYPE_2D_ARRAY : VK_IMAGE_VIEW_TYPE_2D;
        view.format = info.format;
        view.subresourceRange = {aspect_, 0, info.mip_levels, 0, info.array_layers};
        VkImageView handle = VK_NULL_HANDLE;
        RAMUS_VK_CHECK(vkCreateImageView(context.device(), &view, nullptr, &handle));
        view_ = UniqueImageView(context.device(), handle);
    } catch (...) {
        release();
        throw;
    }
}

Image::Image(Image&& other) noexcept
    : allocator_(other.allocator_), image_(std::move(other.image_)), view_(std::move(other.view_)),
      allocation_(std::exchange(other.allocation_, Allocation{})), format_(other.format_),
      extent_(other.extent_), aspect_(other.aspect_), mip_levels_(other.mip_levels_),
      array_layers_(other.array_layers_) {}

Image& Image::operator=(Image&& other) noexcept {
    if (this != &other) {
        release();
        allocator_ = other.allocator_;
        image_ = std::move(other.image_);
        view_ = std::move(other.view_);
        allocation_ = std::exchange(other.allocation_, Allocation{});
        format_ = other.format_;
        extent_ = other.extent_;
        aspect_ = other.aspect_;
        mip_levels_ = other.mip_levels_;
        array_layers_ = other.array_layers_;
    }
    return *this;
}

Image::~Image() {
    release();
}

void Image::release() noexcept {
    view_.reset();
    image_.reset();
    if (allocator_ && allocation_) {
        allocator_->free(allocation_);
    }
    allocation_ = Allocation{};
}

} // namespace ramus::engine
