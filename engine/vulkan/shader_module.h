#pragma once
// Shader modules from the SPIR-V embedded at build time (shaders/shader_registry.h).
#include "engine/vulkan/handle.h"

#include <cstdint>
#include <span>
#include <string_view>

#include <vulkan/vulkan.h>

namespace ramus::engine {

class Context;

/// A module from SPIR-V words (throws Error when empty).
UniqueShaderModule create_shader_module(Context& context, std::span<const std::uint32_t> words);
/// A module of the embedded shader `name`, e.g. "mesh.vert" (throws Error for an unknown name).
UniqueShaderModule create_shader_module(Context& context, std::string_view name);

} // namespace ramus::engine
