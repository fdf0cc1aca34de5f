#pragma once
// The engine's (and passes') one error approach: exceptions from this hierarchy. what() is one
// line without a trailing period, fit for `ramus: error: <what()>`.
//  - VulkanError: a Vulkan call returned a failure VkResult (RAMUS_VK_CHECK, all builds), or a
//    required Vulkan capability (device, feature, memory type) is missing.
//  - GraphError: a render-graph declaration mistake (cycle, read of a never-written resource,
//    unknown resource name, conflicting declaration).
//  - Error: any other engine failure (bad argument, size limits, I/O of images).
#include <stdexcept>
#include <string>
#include <string_view>

#include <vulkan/vulkan.h>

namespace ramus::engine {

class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A Vulkan call failed; result() is the VkResult it returned (VK_ERROR_UNKNOWN for failures
/// without a VkResult, e.g. "no Vulkan device found").
class VulkanError : public Error {
public:
    explicit VulkanError(const std::string& message, VkResult result = VK_ERROR_UNKNOWN)
        : Error(message), result_(result) {}
    /// "<call> failed: <VK_RESULT_NAME>" for a failed call.
    static VulkanError call_failed(std::string_view call, VkResult result);
    VkResult result() const noexcept { return result_; }

private:
    VkResult result_;
};

/// The render graph was declared inconsistently (cycle, read before any write, unknown name).
class GraphError : public Error {
public:
    using Error::Error;
};

/// The VkResult's enumerator name, e.g. "VK_ERROR_OUT_OF_DEVICE_MEMORY".
const char* vk_result_name(VkResult result) noexcept;

/// Throws VulkanError(call, result) when result is negative (an error code). Positive
/// non-error codes (VK_INCOMPLETE, VK_SUBOPTIMAL_KHR, VK_TIMEOUT ...) are returned to the caller.
inline VkResult check_vk(VkResult result, const char* call) {
    if (result < 0) {
        throw VulkanError::call_failed(call, result);
    }
    return result;
}

} // namespace ramus::engine

/// Checks a VkResult-returning expression in every build type; throws engine::VulkanError naming
/// the expression and the result on failure, evaluates to the (non-negative) VkResult otherwise.
#define RAMUS_VK_CHECK(expr) ::ramus::engine::check_vk((expr), #expr)
