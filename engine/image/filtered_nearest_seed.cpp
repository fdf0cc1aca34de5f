#include "engine/image/filtered_nearest_seed.h"

#include "engine/core/error.h"

#include <cmath>
#include <limits>
#include <string>

namespace ramus::engine::image {

double background_metric(double pixel_distance, double seed_depth, double exponent) {
    return pixel_distance * std::pow(seed_depth, exponent);
}

FilteredSeedResult filtered_nearest_seed(int width, int height, std::span<const PixelClass> classes,
                                         std::span<const float> depth, float exponent) {
    if (width < 1 || height < 1) {
        throw Error("filtered_nearest_seed: image size must be positive");
    }
    const std::size_t count = std::size_t(width) * std::size_t(height);
    if (classes.size() != count || depth.size() != count) {
        throw Error("filtered_nearest_seed: class/depth images must have " + std::to_string(count) +
                    " pixels");
    }
    struct Seed {
        int x, y;
        double depth, weight;
    };
    std::vector<Seed> seeds;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const std::size_t i = std::size_t(y) * width + x;
            if (classes[i] == PixelClass::Contour) {
                seeds.push_back({x, y, depth[i], std::pow(double(depth[i]), double(exponent))});
            }
        }
    }
    FilteredSeedResult r;
    r.width = width;
    r.height = height;
    r.nearest.assign(count, -1);
    r.distance.assign(count, std::numeric_limits<float>::infinity());
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const std::size_t i = std::size_t(y) * width + x;
            const PixelClass c = classes[i];
            if (c == PixelClass::Contour) {
                r.nearest[i] = static_cast<std::int32_t>(i);
                r.distance[i] = 0.0f;
                continue;
            }
            double best = std::numeric_limits<double>::infinity();
            const Seed* best_seed = nullptr;
            for (const Seed& s : seeds) {
                if (c == PixelClass::Surface && !(s.depth > depth[i])) {
                    continue;
                }
                const double dx = s.x - x;
                const double dy = s.y - y;
                const double d = std::sqrt(dx * dx + dy * dy);
                const double m = c == PixelClass::Surface ? d : d * s.weight;
                if (m < best) {
                    best = m;
                    best_seed = &s;
                }
            }
            if (best_seed) {
                r.nearest[i] = best_seed->y * width + best_seed->x;
                const double dx = best_seed->x - x;
                const double dy = best_seed->y - y;
                r.distance[i] = static_cast<float>(std::sqrt(dx * dx + dy * dy));
            }
        }
    }
    return r;
}

} // namespace ramus::engine::image
