#pragma once
// Parsing of option values shared by the rendering commands. Failures throw
// std::invalid_argument with a one-line message (the tool prints `ramus: error: <what>`, exit 1).
#include "engine/scene/orbit_camera.h"

#include <cstdint>
#include <string>

namespace ramus::app {

/// Largest accepted image side and pixel count: absurd sizes are refused before any allocation.
inline constexpr std::uint32_t kMaxImageSide = 16384;
inline constexpr std::uint64_t kMaxImagePixels = std::uint64_t{1} << 28;

struct ImageSize {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
};

/// "WxH" (also "WXH"), each side 1..16384, at most 2^28 pixels.
ImageSize parse_image_size(const std::string& text);

/// "azimuth,elevation[,distance]" in degrees and world units; finite numbers, elevation within
/// [-89, 89], distance > 0 when given (omitted: frame the mesh).
engine::OrbitCameraSpec parse_camera(const std::string& text);

/// "y" or "z" (case-insensitive).
engine::UpAxis parse_up_axis(const std::string& text);

} // namespace ramus::app
