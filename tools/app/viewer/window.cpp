#include "tools/app/viewer/window.h"

#if defined(RAMUS_HAVE_VIEWER)

#include "engine/core/error.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <mutex>
#include <string>

namespace ramus::app::viewer {
namespace {

std::string last_glfw_error() {
    const char* text = nullptr;
    const int code = glfwGetError(&text);
    if (code == GLFW_NO_ERROR) {
        return "unknown GLFW error";
    }
    return std::string(text ? text : "") + " (GLFW error " + std::to_string(code) + ")";
}

InputSink* sink_of(GLFWwindow* w) {
    return static_cast<InputSink*>(glfwGetWindowUserPointer(w));
}

} // namespace

Window::Window(std::uint32_t width, std::uint32_t height, const std::string& title) {
    if (glfwInit() != GLFW_TRUE) {
        throw engine::Error("cannot open a window: " + last_glfw_error() +
                            "; is DISPLAY set (try xvfb-run -a)?");
    }
    if (glfwVulkanSupported() != GLFW_TRUE) {
        glfwTerminate();
        throw engine::Error("GLFW finds no Vulkan loader for window surfaces");
    }
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    window_ = glfwCreateWindow(static_cast<int>(width), static_cast<int>(height), title.c_str(),
                               nullptr, nullptr);
    if (!window_) {
        const std::string why = last_glfw_error();
        glfwTerminate();
        throw engine::Error("cannot create a window: " + why);
    }
    glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int mods) {
        if (InputSink* s = sink_of(w)) {
            double x = 0.0, y = 0.0;
            glfwGetCursorPos(w, &x, &y);
            s->on_mouse_button(button, action == GLFW_PRESS, x, y, mods);
        }
    });
    glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) {
        if (InputSink* s = sink_of(w)) {
            s->on_cursor(x, y);
        }
    });
    glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) {
        if (InputSink* s = sink_of(w)) {
            s->on_scroll(dy);
        }
    });
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int mods) {
        if (InputSink* s = sink_of(w)) {
            s->on_key(key, action != GLFW_RELEASE, action == GLFW_REPEAT, mods);
        }
    });
}

Window::~Window() {
    glfwDestroyWindow(window_);
    glfwTerminate();
}

std::vector<std::string> Window::required_instance_extensions() const {
    std::uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    if (!names) {
        throw engine::Error("GLFW reports no Vulkan surface extensions: " + last_glfw_error());
    }
    return {names, names + count};
}

VkSurfaceKHR Window::create_surface(VkInstance instance) const {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    RAMUS_VK_CHECK(glfwCreateWindowSurface(instance, window_, nullptr, &surface));
    return surface;
}

VkExtent2D Window::framebuffer_size() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return {static_cast<std::uint32_t>(w > 0 ? w : 0), static_cast<std::uint32_t>(h > 0 ? h : 0)};
}

bool Window::should_close() const {
    return glfwWindowShouldClose(window_) == GLFW_TRUE;
}
void Window::request_close() {
    glfwSetWindowShouldClose(window_, GLFW_TRUE);
}
void Window::set_title(const std::string& title) {
    glfwSetWindowTitle(window_, title.c_str());
}
void Window::request_size(std::uint32_t width, std::uint32_t height) {
    glfwSetWindowSize(window_, static_cast<int>(width), static_cast<int>(height));
}
void Window::poll() {
    glfwPollEvents();
}
void Window::wait() {
    glfwWaitEventsTimeout(0.1);
}
void Window::set_input(InputSink* sink) {
    glfwSetWindowUserPointer(window_, sink);
}

} // namespace ramus::app::viewer
#endif // RAMUS_HAVE_VIEWER
