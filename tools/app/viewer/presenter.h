#pragma once
// Puts rendered frames on the window without a host round trip: the frame renderer's graph blits
// its final image straight into the acquired swapchain image (frame::FrameTarget), then this
// records the Dear ImGui overlay into the same command buffer (a render pass, load = keep the
// frame, ending in PRESENT_SRC) and presents. Frames are paced by the renderer's engine::FrameLoop
// (two in flight): per loop slot an image-available semaphore, per swapchain image a
// render-finished semaphore and a framebuffer. A screenshot copies the swapchain image into a
// host buffer in the same command buffer (before or after the UI).
// Resize/out-of-date: the swapchain and the framebuffers are re-created from the window's
// framebuffer size; the caller renders the next frame at the new extent().
#include "engine/vulkan/buffer.h"
#include "engine/vulkan/frame_loop.h"
#include "engine/vulkan/handle.h"
#include "engine/vulkan/swapchain.h"
#include "passes/frame/frame_renderer.h"

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

struct ImDrawData;

namespace ramus::engine {
class Context;
}

namespace ramus::app::viewer {

class Window;

/// A swapchain image read back: RGBA8 (R first), rows top first.
struct Screenshot {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<std::uint8_t> rgba;
};

/// Where in the frame a screenshot is taken.
enum class ScreenshotPoint { none, before_ui, after_ui };

/// An acquired swapchain image and the semaphores of its frame's submission.
struct AcquiredImage {
    std::uint32_t index = 0;
    frame::FrameTarget target;    ///< for FrameRenderer::submit_*
    engine::FrameSubmitSync sync; ///< wait: acquired; signal: render finished
};

class Presenter {
public:
    /// The loop must be the one the frames are submitted on (FrameRenderer::loop()).
    Presenter(engine::Context& context, Window& window, bool vsync, engine::FrameLoop& loop);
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

    /// Waits until the loop's next slot is free, then acquires an image. nullopt when the
    /// swapchain is out of date (call sync_size(true) and try again).
    std::optional<AcquiredImage> acquire();
    /// Records, after the frame's passes: the optional screenshot copy before the UI, the UI
    /// render pass (`ui` draws into it; may be empty), the optional copy after it.
    void record_ui(VkCommandBuffer cmd, const AcquiredImage& image,
                   const std::function<void(VkCommandBuffer)>& ui, ScreenshotPoint shot);
    /// Presents the image once its frame (the loop's frame number) is submitted; with a
    /// screenshot, waits for the frame and reads it into `out`.
    void present(const AcquiredImage& image, std::uint64_t frame, ScreenshotPoint shot,
                 Screenshot* out);

    void wait_idle();

private:
    using UniqueRenderPass = engine::DeviceHandle<VkRenderPass, vkDestroyRenderPass>;
    using UniqueFramebuffer = engine::DeviceHandle<VkFramebuffer, vkDestroyFramebuffer>;

    void create_render_pass();
    void create_per_image();

    engine::Context& context_;
    Window& window_;
    engine::FrameLoop& loop_;
    engine::Swapchain swapchain_;
    UniqueRenderPass render_pass_;
    std::vector<UniqueFramebuffer> framebuffers_;
    std::vector<engine::UniqueSemaphore> render_finished_;
    std::array<engine::UniqueSemaphore, engine::kFramesInFlight> image_available_;
    engine::Buffer screenshot_;
    bool vsync_;
};

} // namespace ramus::app::viewer
