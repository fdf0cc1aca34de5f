#include "engine/vulkan/swapchain.h"

#include "engine/core/error.h"
#include "engine/vulkan/context.h"

#include <algorithm>
#include <utility>

namespace ramus::engine {
namespace {

VkSurfaceFormatKHR choose_format(VkPhysicalDevice gpu, VkSurfaceKHR surface) {
    std::uint32_t count = 0;
    RAMUS_VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(gpu, surface, &count, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(count);
    RAMUS_VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(gpu, surface, &count, formats.data()));
    if (formats.empty()) {
        throw VulkanError("the surface offers no formats");
    }
    for (VkFormat wanted : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM}) {
        for (const VkSurfaceFormatKHR& f : formats) {
            if (f.format == wanted && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
                return f;
            }
        }
    }
    throw VulkanError("the surface offers neither B8G8R8A8_UNORM nor R8G8B8A8_UNORM");
}

VkPresentModeKHR choose_present_mode(VkPhysicalDevice gpu, VkSurfaceKHR surface, bool vsync) {
    if (vsync) {
        return VK_PRESENT_MODE_FIFO_KHR; // the one mode every surface supports
    }
    std::uint32_t count = 0;
    RAMUS_VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(gpu, surface, &count, nullptr));
    std::vector<VkPresentModeKHR> modes(count);
    RAMUS_VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(gpu, surface, &count, modes.data()));
    for (VkPresentModeKHR wanted : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR}) {
        if (std::find(modes.begin(), modes.end(), wanted) != modes.end()) {
            return wanted;
        }
    }
    return VK_PRESENT_MODE_FIFO_KHR;
}

} // namespace

Swapchain::Swapchain(Context& context, VkSurfaceKHR surface, VkExtent2D framebuffer, bool vsync)
    : context_(context), surface_(surface) {
    if (surface == VK_NULL_HANDLE) {
        throw VulkanError("swapchain needs a surface");
    }
    VkBool32 supported = VK_FALSE;
    RAMUS_VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(
        context.physical_device(), context.queue_family(), surface, &supported));
    if (!supported) {
        throw VulkanError("the device queue cannot present to the window surface");
    }
    create(framebuffer, vsync);
}

Swapchain::~Swapchain() {
    if (swapchain_) {
        vkDeviceWaitIdle(context_.device());
    }
}

void Swapchain::recreate(VkExtent2D framebuffer, bool vsync) {
    RAMUS_VK_CHECK(vkDeviceWaitIdle(context_.device()));
    create(framebuffer, vsync);
}

void Swapchain::create(VkExtent2D framebuffer, bool vsync) {
    VkPhysicalDevice gpu = context_.physical_device();
    VkDevice device = context_.device();
    VkSurfaceCapabilitiesKHR caps{};
    RAMUS_VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(gpu, surface_, &caps));
    VkExtent2D extent = caps.currentExtent;
    if (extent.width == 0xFFFFFFFFu) { // the surface lets the swapchain decide
        extent.width =
            std::clamp(framebuffer.width, caps.minImageExtent.width, caps.maxImageExtent.width);
        extent.height =
            std::clamp(framebuffer.height, caps.minImageExtent.height, caps.maxImageExtent.height);
    }
    vsync_ = vsync;
    views_.clear();
    images_.clear();
    if (extent.width == 0 || extent.height == 0) {
        swapchain_.reset(); // minimized: nothing to present to
        extent_ = extent;
        return;
    }
    const VkImageUsageFlags usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                    VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                    VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    if ((caps.supportedUsageFlags & usage) != usage) {
        throw VulkanError("the surface does not support transfer and attachment use of images");
    }
    const VkSurfaceFormatKHR format = choose_format(gpu, surface_);
    present_mode_ = choose_present_mode(gpu, surface_, vsync);
    std::uint32_t images = std::max(caps.minImageCount + 1, 3u);
    if (caps.maxImageCount > 0) {
        images = std::min(images, caps.maxImageCount);
    }

    VkSwapchainCreateInfoKHR info{};

    info.sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR;
    info.surface = surface_;
    info.minImageCount = images;
    info.imageFormat = format.format;
    info.imageColorSpace = format.colorSpace;
    info.imageExtent = extent;
    info.imageArrayLayers = 1;
    info.imageUsage = usage;
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = (caps.supportedTransforms & VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR)
                            ? VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR
                            : caps.currentTransform;
    info.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                              ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                              : VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR;
    info.presentMode = present_mode_;
    info.clipped = VK_TRUE;
    info.oldSwapchain = swapchain_.get();
    VkSwapchainKHR handle = VK_NULL_HANDLE;
    RAMUS_VK_CHECK(vkCreateSwapchainKHR(device, &info, nullptr, &handle));
    swapchain_ = UniqueSwapchain(device, handle); // destroys the old one (device is idle)

    std::uint32_t count = 0;
    RAMUS_VK_CHECK(vkGetSwapchainImagesKHR(device, handle, &count, nullptr));
    images_.resize(count);
    RAMUS_VK_CHECK(vkGetSwapchainImagesKHR(device, handle, &count, images_.data()));
    for (VkImage image : images_) {
        VkImageViewCreateInfo view{};
        view.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
        view.image = image;
        view.viewType = VK_IMAGE_VIEW_TYPE_2D;
        view.format = format.format;
        view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        VkImageView v = VK_NULL_HANDLE;
        RAMUS_VK_CHECK(vkCreateImageView(device, &view, nullptr, &v));
        views_.emplace_back(device, v);
    }
    format_ = format.format;
    extent_ = extent;
    min_image_count_ = images;
    ++generation_;
}

AcquireStatus Swapchain::acquire(VkSemaphore signal, std::uint32_t& index) {
    const VkResult r = vkAcquireNextImageKHR(context_.device(), swapchain_.get(), UINT64_MAX,
                                             signal, VK_NULL_HANDLE, &index);
    if (r == VK_ERROR_OUT_OF_DATE_KHR) {
        return AcquireStatus::out_of_date;
    }
    RAMUS_VK_CHECK(r);
    return r == VK_SUBOPTIMAL_KHR ? AcquireStatus::suboptimal : AcquireStatus::ok;
}

AcquireStatus Swapchain::present(VkQueue queue, VkSemaphore wait, std::uint32_t index) {
    VkPresentInfoKHR info{};
    info.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR;
    info.waitSemaphoreCount = 1;
    info.pWaitSemaphores = &wait;
    info.swapchainCount = 1;
    VkSwapchainKHR handle = swapchain_.get();
    info.pSwapchains = &handle;
    info.pImageIndices = &index;
    const VkResult r = vkQueuePresentKHR(queue, &info);
    if (r == VK_ERROR_OUT_OF_DATE_KHR) {
        return AcquireStatus::out_of_date;
    }
    RAMUS_VK_CHECK(r);
    return r == VK_SUBOPTIMAL_KHR ? AcquireStatus::suboptimal : AcquireStatus::ok;
}

const char* Swapchain::present_mode_name(VkPresentModeKHR mode) noexcept {
    switch (mode) {
    case VK_PRESENT_MODE_FIFO_KHR:
        return "FIFO";
    case VK_PRESENT_MODE_MAILBOX_KHR:
        return "MAILBOX";
    case VK_PRESENT_MODE_IMMEDIATE_KHR:
        return "IMMEDIATE";
    case VK_PRESENT_MODE_FIFO_RELAXED_KHR:
        return "FIFO_RELAXED";
    default:
        return "other";
    }
}

} // namespace ramus::engine
