#pragma once
// The Vulkan 1.3 context: instance, optional Khronos validation (with synchronization validation
// and a message counter), physical-device selection, one logical device with one
// graphics+compute queue, the block sub-allocator and one-shot command submission.
//
// Device selection: discrete GPU > integrated GPU > virtual GPU > CPU (lavapipe). The environment
// variable RAMUS_DEVICE=<substring> (or ContextConfig::device_name) picks the first device whose
// name contains the substring, case-insensitively. Required features: synchronization2,
// dynamicRendering, maintenance4, timelineSemaphore, hostQueryReset.
//
// Validation: when enabled, every WARNING or ERROR message of the debug-utils messenger is
// counted (validation_message_count()) and printed to stderr; tests assert the count stays zero.
// Not thread-safe except the message counter; use from one thread.
#include "engine/vulkan/allocator.h"
#include "engine/vulkan/handle.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace ramus::engine {

/// Counts and keeps validation messages; shared so a test can inspect it after the Context is
/// destroyed (leak reports arrive during destruction).
struct ValidationLog {
    std::atomic<std::uint64_t> count{0};
    mutable std::mutex mutex;
    std::vector<std::string> messages; ///< the first 32 messages

    std::vector<std::string> first_messages() const {
        std::lock_guard lock(mutex);
        return messages;
    }
};

/// Builder-style configuration of a Context: `ContextConfig{}.validation(true).verbose(true)`.
struct ContextConfig {
    std::string app_name = "ramus";
    bool enable_validation = false;
    /// Print the device list and the chosen device to stderr.
    bool verbose = false;
    /// Substring of the device name to pick; empty: RAMUS_DEVICE, else the ranking.
    std::string device_name;
    /// Extra instance extensions (e.g. from glfwGetRequiredInstanceExtensions) for a viewer.
    std::vector<std::string> instance_extensions;
    /// Extra device extensions (e.g. VK_KHR_swapchain) for a viewer.
    std::vector<std::string> device_extensions;
    /// Creates a presentation surface once the instance exists (viewer only); the chosen queue
    /// must then be able to present to it. The Context owns (destroys) the surface.
    std::function<VkSurfaceKHR(VkInstance)> create_surface;
    /// Where validation messages are counted (a fresh log when null).
    std::shared_ptr<ValidationLog> log;

    ContextConfig& name(std::string n) {
        app_name = std::move(n);
        return *this;
    }
    ContextConfig& validation(bool on) {
        enable_validation = on;
        return *this;
    }
    ContextConfig& print_devices(bool on) {
        verbose = on;
        return *this;
    }
    ContextConfig& device(std::string substring) {
        device_name = std::move(substring);
        return *this;
    }
    ContextConfig& instance_extension(std::string e) {
        instance_extensions.push_back(std::move(e));
        return *this;
    }
    ContextConfig& device_extension(std::string e) {
        device_extensions.push_back(std::move(e));
        return *this;
    }
    ContextConfig& validation_log(std::shared_ptr<ValidationLog> l) {
        log = std::move(l);
        return *this;
    }
    ContextConfig& surface(std::function<VkSurfaceKHR(VkInstance)> f) {
        create_surface = std::move(f);
        return *this;
    }
};

/// True when the Vulkan loader finds at least one physical device (tests skip otherwise).
bool vulkan_device_available();

class Context {
public:
    /// Throws VulkanError("no Vulkan device found (install mesa-vulkan-drivers for lavapipe)")
    /// without a device, or when validation is requested and the layer is not installed.
    explicit Context(const ContextConfig& config = {});
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    VkInstance instance() const noexcept { return instance_; }
    VkPhysicalDevice physical_device() const noexcept { return physical_device_; }
    VkDevice device() const noexcept { return device_; }
    VkQueue queue() const noexcept { return queue_; }
    std::uint32_t queue_family() const noexcept { return queue_family_; }
    VkSurfaceKHR surface() const noexcept { return surface_; }
    const VkPhysicalDeviceProperties& properties() const noexcept { return properties_; }
    std::string device_name() const { return properties_.deviceName; }
    /// Nanoseconds per timestamp tick; valid bits of the queue's timestamps (0: unsupported).
    double timestamp_period_ns() const noexcept { return properties_.limits.timestampPeriod; }
    std::uint32_t timestamp_valid_bits() const noexcept { return timestamp_valid_bits_; }
    bool validation_enabled() const noexcept { return messenger_ != VK_NULL_HANDLE; }
    bool geometry_shader_supported() const noexcept { return geometry_shader_; }

    /// Number of validation WARNING/ERROR messages received so far (0 without validation).
    std::uint64_t validation_message_count() const noexcept { return log_->count.load(); }
    /// The first messages received (at most 32), for test failure output.
    std::vector<std::string> validation_messages() const { return log_->first_messages(); }
    const std::shared_ptr<ValidationLog>& validation_log() const noexcept { return log_; }

    Allocator& allocator() noexcept { return *allocator_; }

    /// Names an object for validation messages (no-op without validation).
    void set_debug_name(VkObjectType type, std::uint64_t handle, const std::string& name) const;

    /// Records commands with `record` into a fresh primary command buffer, submits it on the
    /// queue and waits for its fence (throws VulkanError on failure or after 10 minutes).
    void submit_once(const std::function<void(VkCommandBuffer)>& record);
    void wait_idle();

private:
    static VKAPI_ATTR VkBool32 VKAPI_CALL on_message(
        VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT type,
        const VkDebugUtilsMessengerCallbackDataEXT* data, void* user);
    void create_instance(const ContextConfig& config);
    void select_device(const ContextConfig& config);
    void create_device(const ContextConfig& config);
    void destroy() noexcept;

    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    PFN_vkSetDebugUtilsObjectNameEXT set_object_name_ = nullptr;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_device_ = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties_{};
    std::uint32_t queue_family_ = 0;
    std::uint32_t timestamp_valid_bits_ = 0;
    bool geometry_shader_ = false;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    std::unique_ptr<Allocator> allocator_;
    UniqueCommandPool one_shot_pool_;

    std::shared_ptr<ValidationLog> log_;
};

} // namespace ramus::engine
