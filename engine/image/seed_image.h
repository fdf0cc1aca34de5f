#pragma once
// Decoding the JFA's seed image (R32_UINT, x | y << 16 of the chosen contour pixel, 0xffffffff
// none; passes/jfa_pass.h) on the CPU, e.g. for `ramus render --dump DIR` (seed.pfm: distance in
// pixels to the chosen seed, before scaling).
#include <cstdint>
#include <span>
#include <vector>

namespace ramus::engine::image {

inline constexpr std::uint32_t kJfaNoSeed = 0xffffffffu;

/// Distance in pixels from every pixel to its packed seed; +inf where there is none. Throws
/// engine::Error when seeds.size() != width * height or a seed lies outside the image.
std::vector<float> seed_distances(int width, int height, std::span<const std::uint32_t> seeds);

} // namespace ramus::engine::image
