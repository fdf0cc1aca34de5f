#include "engine/image/tube_scene.h"

#include "engine/core/error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ramus::engine::image {

TubeScene rasterize_tubes(int width, int height, const std::vector<Tube>& tubes, float world_per_px,
                          float contour_width) {
    if (width < 1 || height < 1 || width > 16384 || height > 16384 || !(world_per_px > 0.0f) ||
        !(contour_width > 0.0f)) {
        throw Error("rasterize_tubes: sizes, pixel size and contour width must be positive");
    }
    for (const Tube& t : tubes) {
        if (!(t.radius_px > 0.0f) || !(t.depth0 > 0.0f) || !(t.depth1 > 0.0f)) {
            throw Error("rasterize_tubes: tube radius and depths must be positive");
        }
    }
    TubeScene s;
    s.width = width;
    s.height = height;
    const std::size_t n = std::size_t(width) * height;
    s.classes.assign(n, PixelClass::Background);
    s.mask.assign(n, 0);
    s.depth.assign(n, 0.0f);
    s.owner.assign(n, -1);
    std::vector<float> best(n, std::numeric_limits<float>::infinity());
    std::vector<std::uint8_t> ring(n, 0);
    for (std::size_t i = 0; i < tubes.size(); ++i) {
        const Tube& t = tubes[i];
        const float r = t.radius_px;
        const int bx0 = std::max(0, int(std::floor(std::min(t.x0, t.x1) - r - 1)));
        const int bx1 = std::min(width - 1, int(std::ceil(std::max(t.x0, t.x1) + r + 1)));
        const int by0 = std::max(0, int(std::floor(std::min(t.y0, t.y1) - r - 1)));
        const int by1 = std::min(height - 1, int(std::ceil(std::max(t.y0, t.y1) + r + 1)));
        const float ax = t.x1 - t.x0, ay = t.y1 - t.y0;
        const float len2 = ax * ax + ay * ay;
        for (int y = by0; y <= by1; ++y) {
            for (int x = bx0; x <= bx1; ++x) {
                const float px = x + 0.5f - t.x0, py = y + 0.5f - t.y0;
                const float u = len2 > 0 ? std::clamp((px * ax + py * ay) / len2, 0.0f, 1.0f) : 0;
                const float dx = px - u * ax, dy = py - u * ay;
                const float d2 = dx * dx + dy * dy;
                if (d2 > r * r) {
                    continue;
                }
                const float axis_depth = t.depth0 + u * (t.depth1 - t.depth0);
                const float z = axis_depth - std::sqrt(r * r - d2) * world_per_px;
                const std::size_t k = std::size_t(y) * width + x;
                if (z < best[k]) {
                    best[k] = z;
                    s.owner[k] = static_cast<std::int32_t>(i);
                    ring[k] = std::sqrt(d2) > r - contour_width ? 1 : 0;
                }
            }
        }
    }
    for (std::size_t k = 0; k < n; ++k) {
        if (s.owner[k] < 0) {
            continue;
        }
        s.depth[k] = best[k];
        s.classes[k] = ring[k] ? PixelClass::Contour : PixelClass::Surface;
        s.mask[k] = ring[k] ? 255 : 128;
    }
    return s;
}

std::vector<Tube> demo_tubes(int width, int height) {
    const float w = float(width), h = float(height);
    const float r = h / 1080.0f; // radii in 1080p pixels, scaled
    std::vector<Tube> t;
    // Trunk from the bottom, then two levels of branches at decreasing depth and radius.
    t.push_back({0.50f * w, 1.05f * h, 0.50f * w, 0.62f * h, 60 * r, 12.0f, 11.0f});
    t.push_back({0.50f * w, 0.62f * h, 0.30f * w, 0.35f * h, 42 * r, 11.0f, 9.0f});
    t.push_back({0.50f * w, 0.62f * h, 0.72f * w, 0.38f * h, 40 * r, 11.0f, 13.0f});
    t.push_back({0.30f * w, 0.35f * h, 0.18f * w, 0.08f * h, 26 * r, 9.0f, 8.5f});
    t.push_back({0.30f * w, 0.35f * h, 0.42f * w, 0.10f * h, 24 * r, 9.0f, 10.5f});
    t.push_back({0.72f * w, 0.38f * h, 0.88f * w, 0.12f * h, 25 * r, 13.0f, 12.0f});
    t.push_back({0.72f * w, 0.38f * h, 0.60f * w, 0.07f * h, 22 * r, 13.0f, 14.0f});
    // A vessel crossing in front of the trunk (paper Fig. 6 situation).
    t.push_back({0.22f * w, 0.75f * h, 0.80f * w, 0.80f * h, 30 * r, 7.0f, 7.5f});
    return t;
}

} // namespace ramus::engine::image
