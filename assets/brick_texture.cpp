#include "assets/brick_texture.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ramus::assets {
namespace {

std::uint32_t mix32(std::uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

float unit(std::uint32_t h) {
    return float(h >> 8) / 16777216.0f;
}

} // namespace

engine::Rgba8Image make_brick_texture(const BrickTextureSpec& spec) {
    if (spec.width < 16 || spec.height < 8 || spec.width > 4096 || spec.height > 4096) {
        throw std::invalid_argument("brick texture size must be 16..4096 x 8..4096 pixels");
    }
    const std::uint32_t course = spec.height / 2, brick = spec.width / 2;
    if (spec.mortar == 0 || 4 * spec.mortar >= course) {
        throw std::invalid_argument("brick mortar must be 1 pixel to under a quarter of a course");
    }
    engine::Rgba8Image image;
    image.width = spec.width;
    image.height = spec.height;
    image.pixels.resize(std::size_t(spec.width) * spec.height * 4);
    const float half = 0.5f * float(spec.mortar);
    for (std::uint32_t y = 0; y < spec.height; ++y) {
        const std::uint32_t row = y / course;
        const std::uint32_t shift = row % 2 == 1 ? brick / 2 : 0;
        for (std::uint32_t x = 0; x < spec.width; ++x) {
            const std::uint32_t xs = (x + shift) % spec.width;
            const std::uint32_t col = xs / brick;
            // Distance to the nearest joint (the joint is centred on the brick boundaries).
            const float fy = float(y % course) + 0.5f, fx = float(xs % brick) + 0.5f;
            const float dy = std::min(fy, float(course) - fy), dx = std::min(fx, float(brick) - fx);
            const float joint = std::min(dx, dy);
            const std::uint32_t id = mix32(spec.seed * 0x9e3779b9u + row * 131u + col);
            const float tint = 0.85f + 0.3f * unit(id);
            const float grain = 0.92f + 0.16f * unit(mix32(id ^ (y * spec.width + x)));
            float r = 0.62f * tint * grain, g = 0.25f * tint * grain, b = 0.16f * tint * grain;
            if (joint < half) {
                const float m = 0.78f * (0.95f + 0.1f * unit(mix32(y * 7919u + x)));
                r = g = m;
                b = 0.74f * m / 0.78f;
            } else if (joint < half + 1.5f) {
                // A darker rim where the brick meets the joint gives the bricks some relief.
                const float k = 0.75f + 0.25f * (joint - half) / 1.5f;
                r *= k;
                g *= k;
                b *= k;
            }
            std::uint8_t* p = &image.pixels[(std::size_t(y) * spec.width + x) * 4];
            p[0] = std::uint8_t(std::clamp(r, 0.0f, 1.0f) * 255.0f + 0.5f);
            p[1] = std::uint8_t(std::clamp(g, 0.0f, 1.0f) * 255.0f + 0.5f);
            p[2] = std::uint8_t(std::clamp(b, 0.0f, 1.0f) * 255.0f + 0.5f);
            p[3] = 255;
        }
    }
    return image;
}

} // namespace ramus::assets
