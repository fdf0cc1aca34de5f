#pragma once
// The viewer's GLFW window: GLFW initialisation (once per process), a resizable window without a
// client API (Vulkan draws into it), the instance extensions a Vulkan surface needs and the
// surface itself. Input arrives through the InputSink the viewer installs; Dear ImGui chains its
// own callbacks in front of these (ImGui_ImplGlfw_InitForVulkan with install_callbacks).
// Without a display (no DISPLAY / Wayland) the constructor throws engine::Error with GLFW's
// message; tests run under `xvfb-run -a`.
#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

struct GLFWwindow;

namespace ramus::app::viewer {

/// Receives raw window input (pixel coordinates of the window, y down; mods = GLFW_MOD_* bits).
class InputSink {
public:
    virtual ~InputSink() = default;
    virtual void on_mouse_button(int button, bool pressed, double x, double y, int mods) = 0;
    virtual void on_cursor(double x, double y) = 0;
    virtual void on_scroll(double dy) = 0;
    /// pressed: press or auto-repeat (repeat = true); released keys come with pressed = false.
    virtual void on_key(int key, bool pressed, bool repeat, int mods) = 0;
};

class Window {
public:
    /// Throws engine::Error when GLFW cannot initialise or has no Vulkan support.
    Window(std::uint32_t width, std::uint32_t height, const std::string& title);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    /// glfwGetRequiredInstanceExtensions as strings.
    std::vector<std::string> required_instance_extensions() const;
    /// Creates a surface on the instance (the caller, normally the Context, destroys it).
    VkSurfaceKHR create_surface(VkInstance instance) const;

    GLFWwindow* handle() const noexcept { return window_; }
    VkExtent2D framebuffer_size() const;
    bool should_close() const;
    void request_close();
    void set_title(const std::string& title);
    /// Asks the window system for a new client size (takes effect after the next poll).
    void request_size(std::uint32_t width, std::uint32_t height);
    void poll();
    /// Blocks until an event arrives (used while minimized).
    void wait();
    void set_input(InputSink* sink);

private:
    GLFWwindow* window_ = nullptr;
};

} // namespace ramus::app::viewer
