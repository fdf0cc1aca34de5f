#pragma once
// Puts rendered frames on the window: the adapter between FrameRenderer (which renders into a
// host-visible readback buffer) and the swapchain. Per frame in flight (kFramesInFlight) a fence,
// an image-available semaphore, a command buffer and a host-visible staging buffer; per swapchain
// image a render-finished semaphore and a framebuffer. Each frame copies the RGBA bytes into the
// staging buffer (swapping R and B for BGRA swapchains), copies that into the acquired image,
// optionally reads the image back for a screenshot, then draws the Dear ImGui overlay in a render
// pass (load = keep the frame) that ends in PRESENT_SRC, and presents.
// Resize/out-of-date: the swapchain and the framebuffers are re-created from the window's
// framebuffer size; the caller renders the next frame at the new extent().
#include "engine/vulkan/buffer.h"
#include "engine/vulkan/handle.h"
#include "engine/vulkan/swapchain.h"

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

struct ImDrawData;

namespace ramus::engine {
class Context;
}

namespace ramus::app::viewer {

class Window;

inline constexpr std::uint32_t kFramesInFlight = 2;

/// A swapchain image read back: RGBA8 (R first), rows top first.
struct Screenshot {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<std::uint8_t> rgba;
};

/// Where in the frame a screenshot is taken.
enum class ScreenshotPoint { none, before_ui, after_ui };

class Presenter {
public:
    Presenter(engine::Context& context, Window& window, bool vsync);
    ~Presenter();
    Presenter(const Presenter&) = delete;
    Presenter& operator=(const Presenter&) = delete;

    /// The size frames must be rendered at; {0,0} while minimized.
    VkExtent2D extent() const noexcept { return swapchain_.extent(); }
    const engine::Swapchain& swapchain() const noexcept { return swapchain_; }
    VkRenderPass ui_render_pass() const noexcept { return render_pass_.get(); }
    /// Re-creates the swapchain when the window's framebuffer size differs (or when forced, e.g.
    /// after out-of-date). Returns true when it was re-created.
    bool sync_size(bool force = false);
    void set_vsync(bool on);

    /// Presents `rgba` (extent() sized, R first, top row first). `ui` draws the overlay into the
    /// command buffer inside the render pass (may be empty). Returns false when the frame was
    /// skipped (swapchain out of date: call sync_size(true) and render again).
    bool present(std::span<const std::uint8_t> rgba, const std::function<void(VkCommandBuffer)>& ui,
                 ScreenshotPoint shot = ScreenshotPoint::none, Screenshot* out = nullptr);

    void wait_idle();

private:
    struct FrameSlot {
        engine::UniqueCommandPool pool;
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        engine::UniqueFence fence;
        engine::UniqueSemaphore image_available;
        engine::Buffer staging;
    };
    using UniqueRenderPass = engine::DeviceHandle<VkRenderPass, vkDestroyRenderPass>;
    using UniqueFramebuffer = engine::DeviceHandle<VkFramebuffer, vkDestroyFramebuffer>;

    void create_render_pass();
    void create_per_image();

    engine::Context& context_;
    Window& window_;
    engine::Swapchain swapchain_;
    UniqueRenderPass render_pass_;
    std::vector<UniqueFramebuffer> framebuffers_;
    std::vector<engine::UniqueSemaphore> render_finished_;
    std::array<FrameSlot, kFramesInFlight> slots_;
    engine::Buffer screenshot_;
    std::uint32_t slot_ = 0;
    bool vsync_;
};

} // namespace ramus::app::viewer
