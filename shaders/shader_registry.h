#pragma once
// Embedded SPIR-V of the shaders under shaders/ (compiled at build time, see
// cmake/RamusShaders.cmake). No shader is ever read from disk at run time.
#include <cstdint>
#include <span>
#include <string_view>

namespace ramus::shaders {
/// SPIR-V words of the shader whose file name is `name` (e.g. "mesh.vert"); empty if unknown.
std::span<const std::uint32_t> spirv(std::string_view name);
} // namespace ramus::shaders
