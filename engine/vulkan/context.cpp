#include "engine/vulkan/context.h"

#include "engine/core/error.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>

namespace ramus::engine {
namespace {

constexpr const char* validation_layer = "VK_LAYER_KHRONOS_validation";
constexpr const char* no_device_message =
    "no Vulkan device found (install mesa-vulkan-drivers for lavapipe)";
constexpr std::size_t max_kept_messages = 32;
constexpr std::uint64_t submit_timeout_ns = 600ull * 1000 * 1000 * 1000;

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

const char* type_name(VkPhysicalDeviceType type) {
    switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
        return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
        return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
        return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
        return "CPU";
    default:
        return "other";
    }
}

int type_rank(VkPhysicalDeviceType type) {
    switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
        return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
        return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
        return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
        return 3;
    default:
        return 4;
    }
}

bool has_layer(const char* name) {
    std::uint32_t count = 0;
    vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vkEnumerateInstanceLayerProperties(&count, layers.data());
    return std::any_of(layers.begin(), layers.end(), [&](const VkLayerProperties& l) {
        return std::strcmp(l.layerName, name) == 0;
    });
}

bool has_instance_extension(const char* layer, const char* name) {
    std::uint32_t count = 0;
    vkEnumerateInstanceExtensionProperties(layer, &count, nullptr);
    std::vector<VkExtensionProperties> extensions(count);
    vkEnumerateInstanceExtensionProperties(layer, &count, extensions.data());
    return std::any_of(extensions.begin(), extensions.end(), [&](const VkExtensionProperties& e) {
        return std::strcmp(e.extensionName, name) == 0;
    });
}

struct Candidate {
    VkPhysicalDevice device;
    VkPhysicalDeviceProperties properties;
    std::uint32_t queue_family;
    std::string rejection; // empty: usable
};

Candidate examine(VkPhysicalDevice device, VkSurfaceKHR surface,
                  const std::vector<std::string>& device_extensions) {
    Candidate c{device, {}, 0, {}};
    vkGetPhysicalDeviceProperties(device, &c.properties);
    if (c.properties.apiVersion < VK_API_VERSION_1_3) {
        c.rejection = "Vulkan 1.3 not supported";
        return c;
    }
    VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    f12.pNext = &f13;
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    features.pNext = &f12;
    vkGetPhysicalDeviceFeatures2(device, &features);
    if (!f13.synchronization2 || !f13.dynamicRendering || !f13.maintenance4 ||
        !f12.timelineSemaphore || !f12.hostQueryReset) {
        c.rejection = "missing a required feature (synchronization2, dynamicRendering, "
                      "maintenance4, timelineSemaphore, hostQueryReset)";
        return c;
    }
    std::uint32_t ext_count = 0;
    vkEnumerateDeviceExtensionProperties(device, nullptr, &ext_count, nullptr);
    std::vector<VkExtensionProperties> extensions(ext_count);
    vkEnumerateDeviceExtensionProperties(device, nullptr, &ext_count, extensions.data());
    for (const std::string& wanted : device_extensions) {
        if (std::none_of(extensions.begin(), extensions.end(), [&](const VkExtensionProperties& e) {
                return wanted == e.extensionName;
            })) {
            c.rejection = "missing device extension " + wanted;
            return c;
        }
    }
    std::uint32_t family_count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(device, &family_count, nullptr);
    std::vector<VkQueueFamilyProperties> families(family_count);
    vkGetPhysicalDeviceQueueFamilyProperties(device, &family_count, families.data());
    const VkQueueFlags needed = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
    for (std::uint32_t i = 0; i < family_count; ++i) {
        if ((families[i].queueFlags & needed) != needed) {
            continue;
        }
        if (surface != VK_NULL_HANDLE) {
            VkBool32 present = VK_FALSE;
            vkGetPhysicalDeviceSurfaceSupportKHR(device, i, surface, &present);
            if (!present) {
                continue;
            }
        }
        c.queue_family = i;
        return c;
    }
    c.rejection = "no graphics+compute queue" + std::string(surface ? " that can present" : "");
    return c;
}

} // namespace

bool vulkan_device_available() {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.apiVersion = VK_API_VERSION_1_3;
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    VkInstance instance = VK_NULL_HANDLE;
    if (vkCreateInstance(&info, nullptr, &instance) != VK_SUCCESS) {
        return false;
    }
    std::uint32_t count = 0;
    vkEnumeratePhysicalDevices(instance, &count, nullptr);
    vkDestroyInstance(instance, nullptr);
    return count > 0;
}

VKAPI_ATTR VkBool32 VKAPI_CALL Context::on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                   void* user) {
    if (severity < VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
        return VK_FALSE;
    }
    auto* log = static_cast<ValidationLog*>(user);
    const char* text = data && data->pMessage ? data->pMessage : "(no message)";
    const char* level =
        severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT ? "error" : "warning";
    std::fprintf(stderr, "ramus: vulkan validation %s: %s\n", level, text);
    log->count.fetch_add(1);
    std::lock_guard lock(log->mutex);
    if (log->messages.size() < max_kept_messages) {
        log->messages.emplace_back(text);
    }
    return VK_FALSE;
}

Context::Context(const ContextConfig& config)
    : log_(config.log ? config.log : std::make_shared<ValidationLog>()) {
    try {
        create_instance(config);
        if (config.create_surface) {
            surface_ = config.create_surface(instance_);
            if (surface_ == VK_NULL_HANDLE) {
                throw VulkanError("could not create a presentation surface");
            }
        }
        select_device(config);
        create_device(config);
    } catch (...) {
        destroy();
        throw;
    }
}

void Context::create_instance(const ContextConfig& config) {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = config.app_name.c_str();
    app.pEngineName = "ramus";
    app.apiVersion = VK_API_VERSION_1_3;

    std::vector<const char*> layers;
    std::vector<const char*> extensions;
    for (const std::string& e : config.instance_extensions) {
        extensions.push_back(e.c_str());
    }
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    const VkValidationFeatureEnableEXT enables[] = {
        VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    VkDebugUtilsMessengerCreateInfoEXT messenger{
        VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messenger.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messenger.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                            VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                            VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    messenger.pfnUserCallback = &Context::on_message;
    messenger.pUserData = log_.get();

    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    if (config.enable_validation) {
        if (!has_layer(validation_layer)) {
            throw VulkanError("validation requested but VK_LAYER_KHRONOS_validation is not "
                              "installed (install vulkan-validationlayers)",
                              VK_ERROR_LAYER_NOT_PRESENT);
        }
        layers.push_back(validation_layer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
        if (has_instance_extension(validation_layer, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME)) {
            extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
            features.enabledValidationFeatureCount = 1;
            features.pEnabledValidationFeatures = enables;
            messenger.pNext = &features;
        }
        // Chained into the create info so instance creation itself is validated too.
        info.pNext = &messenger;
    }
    info.enabledLayerCount = static_cast<std::uint32_t>(layers.size());
    info.ppEnabledLayerNames = layers.data();
    info.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    const VkResult result = vkCreateInstance(&info, nullptr, &instance_);
    if (result == VK_ERROR_INCOMPATIBLE_DRIVER) {
        throw VulkanError(no_device_message, result);
    }
    if (result != VK_SUCCESS) {
        throw VulkanError::call_failed("vkCreateInstance", result);
    }
    if (config.enable_validation) {
        messenger.pNext = nullptr;
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
        if (!create) {
            throw VulkanError("vkCreateDebugUtilsMessengerEXT is unavailable",
                              VK_ERROR_EXTENSION_NOT_PRESENT);
        }
        RAMUS_VK_CHECK(create(instance_, &messenger, nullptr, &messenger_));
        set_object_name_ = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
            vkGetInstanceProcAddr(instance_, "vkSetDebugUtilsObjectNameEXT"));
    }
}

void Context::select_device(const ContextConfig& config) {
    std::uint32_t count = 0;
    RAMUS_VK_CHECK(vkEnumeratePhysicalDevices(instance_, &count, nullptr));
    if (count == 0) {
        throw VulkanError(no_device_message);
    }
    std::vector<VkPhysicalDevice> devices(count);
    RAMUS_VK_CHECK(vkEnumeratePhysicalDevices(instance_, &count, devices.data()));

    std::string wanted = config.device_name;
    if (wanted.empty()) {
        if (const char* env = std::getenv("RAMUS_DEVICE")) {
            wanted = env;
        }
    }
    std::vector<Candidate> candidates;
    for (VkPhysicalDevice d : devices) {
        candidates.push_back(examine(d, surface_, config.device_extensions));
    }
    if (config.verbose) {
        for (const Candidate& c : candidates) {
            std::fprintf(stderr, "ramus: vulkan device: %s (%s)%s%s\n", c.properties.deviceName,
                         type_name(c.properties.deviceType), c.rejection.empty() ? "" : ": ",
                         c.rejection.c_str());
        }
    }
    const Candidate* best = nullptr;
    std::string names;
    for (const Candidate& c : candidates) {
        names += (names.empty() ? "" : ", ") + std::string(c.properties.deviceName);
        if (!c.rejection.empty()) {
            continue;
        }
        if (!wanted.empty()) {
            if (lower(c.properties.deviceName).find(lower(wanted)) != std::string::npos) {
                best = &c;
                break;
            }
            continue;
        }
        if (!best || type_rank(c.properties.deviceType) < type_rank(best->properties.deviceType)) {
            best = &c;
        }
    }
    if (!best) {
        if (!wanted.empty()) {
            throw VulkanError("no usable Vulkan device matches '" + wanted +
                              "' (devices: " + names + ")");
        }
        throw VulkanError("no usable Vulkan device: " + candidates.front().rejection + " (" +
                          names + ")");
    }
    physical_device_ = best->device;
    properties_ = best->properties;
    queue_family_ = best->queue_family;
    std::uint32_t family_count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physical_device_, &family_count, nullptr);
    std::vector<VkQueueFamilyProperties> families(family_count);
    vkGetPhysicalDeviceQueueFamilyProperties(physical_device_, &family_count, families.data());
    timestamp_valid_bits_ = families[queue_family_].timestampValidBits;
    if (config.verbose) {
        std::fprintf(stderr, "ramus: using vulkan device: %s (%s)\n", properties_.deviceName,
                     type_name(properties_.deviceType));
    }
}

void Context::create_device(const ContextConfig& config) {
    VkPhysicalDeviceFeatures supported{};
    vkGetPhysicalDeviceFeatures(physical_device_, &supported);
    VkPhysicalDeviceVulkan12Features s12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    VkPhysicalDeviceFeatures2 supported2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    supported2.pNext = &s12;
    vkGetPhysicalDeviceFeatures2(physical_device_, &supported2);

    // Optional core features used by later passes are enabled where the device has them.
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    features.features.geometryShader = supported.geometryShader;
    features.features.fragmentStoresAndAtomics = supported.fragmentStoresAndAtomics;
    features.features.vertexPipelineStoresAndAtomics = supported.vertexPipelineStoresAndAtomics;
    features.features.shaderStorageImageWriteWithoutFormat =
        supported.shaderStorageImageWriteWithoutFormat;
    features.features.multiDrawIndirect = supported.multiDrawIndirect;
    features.features.drawIndirectFirstInstance = supported.drawIndirectFirstInstance;
    features.features.independentBlend = supported.independentBlend;
    features.features.wideLines = supported.wideLines;
    features.features.fillModeNonSolid = supported.fillModeNonSolid;
    features.features.shaderInt64 = supported.shaderInt64;
    geometry_shader_ = supported.geometryShader == VK_TRUE;
    VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    f12.timelineSemaphore = VK_TRUE;
    f12.hostQueryReset = VK_TRUE;
    f12.scalarBlockLayout = s12.scalarBlockLayout;
    f12.drawIndirectCount = s12.drawIndirectCount;
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    f13.synchronization2 = VK_TRUE;
    f13.dynamicRendering = VK_TRUE;
    f13.maintenance4 = VK_TRUE;
    features.pNext = &f12;
    f12.pNext = &f13;

    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queue.queueFamilyIndex = queue_family_;
    queue.queueCount = 1;
    queue.pQueuePriorities = &priority;
    std::vector<const char*> extensions;
    for (const std::string& e : config.device_extensions) {
        extensions.push_back(e.c_str());
    }
    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    info.pNext = &features;
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queue;
    info.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    RAMUS_VK_CHECK(vkCreateDevice(physical_device_, &info, nullptr, &device_));
    vkGetDeviceQueue(device_, queue_family_, 0, &queue_);
    allocator_ = std::make_unique<Allocator>(physical_device_, device_);

    VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
    pool.queueFamilyIndex = queue_family_;
    VkCommandPool handle = VK_NULL_HANDLE;
    RAMUS_VK_CHECK(vkCreateCommandPool(device_, &pool, nullptr, &handle));
    one_shot_pool_ = UniqueCommandPool(device_, handle);
}

Context::~Context() {
    destroy();
}

void Context::destroy() noexcept {
    if (device_ != VK_NULL_HANDLE) {
        vkDeviceWaitIdle(device_);
        one_shot_pool_.reset();
        allocator_.reset();
        vkDestroyDevice(device_, nullptr);
        device_ = VK_NULL_HANDLE;
    }
    if (surface_ != VK_NULL_HANDLE) {
        vkDestroySurfaceKHR(instance_, surface_, nullptr);
        surface_ = VK_NULL_HANDLE;
    }
    if (messenger_ != VK_NULL_HANDLE) {
        auto destroy_messenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy_messenger) {
            destroy_messenger(instance_, messenger_, nullptr);
        }
        messenger_ = VK_NULL_HANDLE;
    }
    if (instance_ != VK_NULL_HANDLE) {
        vkDestroyInstance(instance_, nullptr);
        instance_ = VK_NULL_HANDLE;
    }
}

void Context::submit_once(const std::function<void(VkCommandBuffer)>& record) {
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = one_shot_pool_.get();
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    VkCommandBuffer cb = VK_NULL_HANDLE;
    RAMUS_VK_CHECK(vkAllocateCommandBuffers(device_, &alloc, &cb));
    struct Free {
        VkDevice device;
        VkCommandPool pool;
        VkCommandBuffer cb;
        ~Free() { vkFreeCommandBuffers(device, pool, 1, &cb); }
    } free_cb{device_, one_shot_pool_.get(), cb};

    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    RAMUS_VK_CHECK(vkBeginCommandBuffer(cb, &begin));
    record(cb);
    RAMUS_VK_CHECK(vkEndCommandBuffer(cb));

    VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence fence_handle = VK_NULL_HANDLE;
    RAMUS_VK_CHECK(vkCreateFence(device_, &fence_info, nullptr, &fence_handle));
    UniqueFence fence(device_, fence_handle);
    VkCommandBufferSubmitInfo cb_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cb_info.commandBuffer = cb;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cb_info;
    RAMUS_VK_CHECK(vkQueueSubmit2(queue_, 1, &submit, fence.get()));
    const VkResult waited = vkWaitForFences(device_, 1, &fence_handle, VK_TRUE, submit_timeout_ns);
    if (waited == VK_TIMEOUT) {
        throw VulkanError("GPU work did not finish within 10 minutes", VK_TIMEOUT);
    }
    RAMUS_VK_CHECK(waited);
}

void Context::set_debug_name(VkObjectType type, std::uint64_t handle,
                             const std::string& name) const {
    if (!set_object_name_ || name.empty() || handle == 0) {
        return;
    }
    VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
    info.objectType = type;
    info.objectHandle = handle;
    info.pObjectName = name.c_str();
    set_object_name_(device_, &info);
}

void Context::wait_idle() {
    RAMUS_VK_CHECK(vkDeviceWaitIdle(device_));
}

} // namespace ramus::engine
