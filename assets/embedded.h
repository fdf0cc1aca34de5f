#pragma once
// The data files under assets/ (assets/README.md), embedded at build time
// (cmake/RamusEmbed.cmake). Names are paths below assets/, e.g. "textures/brick.png".
#include <cstdint>
#include <span>
#include <string_view>

namespace ramus::assets {

/// The bytes of an embedded file; empty for an unknown name.
std::span<const std::uint8_t> embedded_file(std::string_view name);

} // namespace ramus::assets
