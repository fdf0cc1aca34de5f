#include "engine/vulkan/sampler.h"

#include "engine/core/error.h"
#include "engine/vulkan/context.h"
#include "engine/vulkan/shader_module.h"
#include "shaders/shader_registry.h"

#include <string>

namespace ramus::engine {

UniqueSampler create_sampler(Context& context, VkFilter filter, VkSamplerAddressMode address) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = filter;
    info.minFilter = filter;
    info.mipmapMode =
        filter == VK_FILTER_LINEAR ? VK_SAMPLER_MIPMAP_MODE_LINEAR : VK_SAMPLER_MIPMAP_MODE_NEAREST;
    info.addressModeU = address;
    info.addressModeV = address;
    info.addressModeW = address;
    info.maxLod = VK_LOD_CLAMP_NONE;
    VkSampler sampler = VK_NULL_HANDLE;
    RAMUS_VK_CHECK(vkCreateSampler(context.device(), &info, nullptr, &sampler));
    return UniqueSampler(context.device(), sampler);
}

UniqueShaderModule create_shader_module(Context& context, std::span<const std::uint32_t> words) {
    if (words.empty()) {
        throw Error("empty SPIR-V");
    }
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = words.size_bytes();
    info.pCode = words.data();
    VkShaderModule module = VK_NULL_HANDLE;
    RAMUS_VK_CHECK(vkCreateShaderModule(context.device(), &info, nullptr, &module));
    return UniqueShaderModule(context.device(), module);
}

UniqueShaderModule create_shader_module(Context& context, std::string_view name) {
    const std::span<const std::uint32_t> words = ramus::shaders::spirv(name);
    if (words.empty()) {
        throw Error("no embedded shader named '" + std::string(name) + "'");
    }
    return create_shader_module(context, words);
}

} // namespace ramus::engine
