#pragma once
// Exact Euclidean distance transform of a binary seed image (Felzenszwalb & Huttenlocher 2012,
// "Distance Transforms of Sampled Functions"): two separable 1D passes (columns, then the lower
// envelope of parabolas along rows), O(width*height). Used as the CPU reference for the JFA and
// by `ramus bench jfa` as the exact baseline. No depth filter (see filtered_nearest_seed.h).
#include <cstdint>
#include <span>
#include <vector>

namespace ramus::engine::image {

/// No seed reaches the pixel (the image has no seeds).
inline constexpr std::uint32_t kNoSeedDistance2 = UINT32_MAX;
inline constexpr std::int32_t kNoSeed = -1;

struct EdtResult {
    int width = 0;
    int height = 0;
    /// Exact squared pixel distance to the nearest seed, row-major (y*width+x); kNoSeedDistance2
    /// where the image has no seed at all.
    std::vector<std::uint32_t> distance2;
    /// Row-major index (y*width+x) of one nearest seed, kNoSeed where there is none. Ties go to
    /// any nearest seed.
    std::vector<std::int32_t> nearest;
};

/// seeds: width*height bytes, row-major, nonzero = seed. Throws engine::Error on a size mismatch
/// or dimensions outside [1, 32768].
EdtResult exact_edt(int width, int height, std::span<const std::uint8_t> seeds);

} // namespace ramus::engine::image
