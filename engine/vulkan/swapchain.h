#pragma once
// A presentation swapchain on a VkSurfaceKHR owned by someone else (usually the Context, see
// ContextConfig::surface). Images are B8G8R8A8/R8G8B8A8 UNORM when the surface offers them (the
// frames the viewer shows are already sRGB-encoded bytes, so an _SRGB format would encode twice),
// with usage COLOR_ATTACHMENT | TRANSFER_DST | TRANSFER_SRC (copies in, UI drawn on top,
// screenshots read back). Present mode: vsync on = FIFO (always available); off = MAILBOX, else
// IMMEDIATE, else FIFO.
//
// Resize / out-of-date: call recreate() with the new framebuffer size; the old swapchain is handed
// to vkCreateSwapchainKHR as oldSwapchain and destroyed after the device is idle. A zero-sized
// framebuffer (minimized window) cannot have a swapchain: valid() is then false until the next
// recreate with a non-zero size.
#include "engine/vulkan/handle.h"

#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

namespace ramus::engine {

class Context;

using UniqueSwapchain = DeviceHandle<VkSwapchainKHR, vkDestroySwapchainKHR>;

/// What acquire() found.
enum class AcquireStatus { ok, suboptimal, out_of_date };

class Swapchain {
public:
    /// Throws VulkanError when the queue cannot present to the surface or creation fails.
    Swapchain(Context& context, VkSurfaceKHR surface, VkExtent2D framebuffer, bool vsync);
    ~Swapchain();
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    /// Re-creates the images for a new framebuffer size and/or vsync setting (waits for the
    /// device to be idle first).
    void recreate(VkExtent2D framebuffer, bool vsync);

    bool valid() const noexcept { return static_cast<bool>(swapchain_); }
    VkSwapchainKHR handle() const noexcept { return swapchain_.get(); }
    VkFormat format() const noexcept { return format_; }
    VkExtent2D extent() const noexcept { return extent_; }
    VkPresentModeKHR present_mode() const noexcept { return present_mode_; }
    bool vsync() const noexcept { return vsync_; }
    std::uint32_t min_image_count() const noexcept { return min_image_count_; }
    std::uint32_t image_count() const noexcept {
        return static_cast<std::uint32_t>(images_.size());
    }
    VkImage image(std::uint32_t index) const { return images_.at(index); }
    VkImageView view(std::uint32_t index) const { return views_.at(index).get(); }
    /// Incremented by every successful (re)creation: dependants (framebuffers) compare it.
    std::uint64_t generation() const noexcept { return generation_; }

    /// Acquires the next image, signalling `signal` when it is ready.
    AcquireStatus acquire(VkSemaphore signal, std::uint32_t& index);
    /// Presents image `index` after `wait`; returns out_of_date/suboptimal for the caller to
    /// recreate.
    AcquireStatus present(VkQueue queue, VkSemaphore wait, std::uint32_t index);

    /// "FIFO", "MAILBOX", "IMMEDIATE", "FIFO_RELAXED" or the enumerator number.
    static const char* present_mode_name(VkPresentModeKHR mode) noexcept;

private:
    void create(VkExtent2D framebuffer, bool vsync);

    Context& context_;
    VkSurfaceKHR surface_;
    UniqueSwapchain swapchain_;
    std::vector<VkImage> images_;
    std::vector<UniqueImageView> views_;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    VkExtent2D extent_{0, 0};
    VkPresentModeKHR present_mode_ = VK_PRESENT_MODE_FIFO_KHR;
    bool vsync_ = true;
    std::uint32_t min_image_count_ = 2;
    std::uint64_t generation_ = 0;
};

} // namespace ramus::engine
