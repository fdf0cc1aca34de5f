#include "engine/image/seed_image.h"

#include "engine/core/error.h"

#include <cmath>
#include <limits>
#include <string>

namespace ramus::engine::image {

std::vector<float> seed_distances(int width, int height, std::span<const std::uint32_t> seeds) {
    if (width < 1 || height < 1 || seeds.size() != std::size_t(width) * std::size_t(height)) {
        throw Error("seed_distances: seed image size does not match " + std::to_string(width) +
                    "x" + std::to_string(height));
    }
    std::vector<float> out(seeds.size());
    for (std::size_t i = 0; i < seeds.size(); ++i) {
        const std::uint32_t s = seeds[i];
        if (s == kJfaNoSeed) {
            out[i] = std::numeric_limits<float>::infinity();
            continue;
        }
        const int sx = int(s & 0xffffu), sy = int(s >> 16);
        if (sx >= width || sy >= height) {
            throw Error("seed_distances: seed " + std::to_string(sx) + "," + std::to_string(sy) +
                        " outside the image");
        }
        const double dx = sx - double(i % width), dy = sy - double(i / width);
        out[i] = float(std::sqrt(dx * dx + dy * dy));
    }
    return out;
}

} // namespace ramus::engine::image
