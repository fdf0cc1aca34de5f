#pragma once
// The project's own brick texture (the default of the `texture` style, paper Fig. 23), made
// procedurally: running-bond bricks (two courses per tile, the second offset by half a brick)
// separated by light mortar joints, each brick tinted by a hash of its index with a fine grain.
// Deterministic and tileable (the tile is one period in both directions).
#include "engine/core/png_io.h"

#include <cstdint>

namespace ramus::assets {

struct BrickTextureSpec {
    std::uint32_t width = 256;  ///< pixels; two bricks per row (>= 16)
    std::uint32_t height = 128; ///< pixels; two courses (>= 8)
    std::uint32_t mortar = 6;   ///< joint width in pixels (< a quarter of a course)
    std::uint32_t seed = 7;
};

/// Throws std::invalid_argument for sizes outside the documented ranges.
engine::Rgba8Image make_brick_texture(const BrickTextureSpec& spec = {});

} // namespace ramus::assets
