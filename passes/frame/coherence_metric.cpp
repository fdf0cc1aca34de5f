#include "passes/frame/coherence_metric.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ramus::frame {

CoherenceMeter::CoherenceMeter(const CoherenceOptions& options)
    : options_(options), histogram_(kBins, 0) {
    if (!(options.radius > 0.0) || !std::isfinite(options.radius)) {
        throw std::invalid_argument("coherence metric: the radius must be positive");
    }
    if (!(options.depth_tolerance > 0.0) || !(options.jump > 0.0)) {
        throw std::invalid_argument("coherence metric: tolerance and jump must be positive");
    }
}

void CoherenceMeter::add(const SurfaceSample& a, const SurfaceSample& b, std::vector<float>* map) {
    if (a.width != b.width || a.height != b.height) {
        throw std::invalid_argument("coherence metric: frames of different sizes");
    }
    const std::size_t n = std::size_t(a.width) * a.height;
    for (const SurfaceSample* s : {&a, &b}) {
        if (s->depth.size() != n || s->v.size() != n || s->position.size() != n) {
            throw std::invalid_argument("coherence metric: a sample's buffers are short");
        }
    }
    const double r = options_.radius;
    const float tolerance = float(options_.depth_tolerance * r);
    const glm::mat4 clip = b.camera.projection * b.camera.view;
    const float w = float(b.width), h = float(b.height);
    ++pairs_;
    if (map) {
        map->assign(n, std::numeric_limits<float>::quiet_NaN());
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (!(a.depth[i] > 0.0f) || !std::isfinite(a.v[i])) {
            continue;
        }
        ++candidates_;
        const glm::vec3 x = a.position[i];
        const glm::vec4 c = clip * glm::vec4(x, 1.0f);
        if (!(c.w > 0.0f)) {
            continue;
        }
        // Continuous pixel coordinates in b (centres at +0.5) and the four pixels around.
        const float px = (c.x / c.w * 0.5f + 0.5f) * w - 0.5f;
        const float py = (c.y / c.w * 0.5f + 0.5f) * h - 0.5f;
        const float fx = std::floor(px), fy = std::floor(py);
        if (!(fx >= 0.0f && fy >= 0.0f && fx + 1.0f < w && fy + 1.0f < h)) {
            continue;
        }
        const std::uint32_t x0 = std::uint32_t(fx), y0 = std::uint32_t(fy);
        const float tx = px - fx, ty = py - fy;
        const std::array<std::size_t, 4> q = {b.pixel(x0, y0), b.pixel(x0 + 1, y0),
                                              b.pixel(x0, y0 + 1), b.pixel(x0 + 1, y0 + 1)};
        const std::array<float, 4> wt = {(1 - tx) * (1 - ty), tx * (1 - ty), (1 - tx) * ty,
                                         tx * ty};
        float zmin = INFINITY, zmax = -INFINITY, depth = 0.0f, v = 0.0f;
        bool surface = true;
        for (int k = 0; k < 4; ++k) {
            const float z = b.depth[q[k]];
            surface = surface && z > 0.0f && std::isfinite(b.v[q[k]]);
            zmin = std::min(zmin, z);
            zmax = std::max(zmax, z);
            depth += wt[k] * z;
            v += wt[k] * b.v[q[k]];
        }
        // All four on one surface (no depth edge of a radius between them), and that surface is
        // the point: its depth there within the tolerance plus the footprint's own depth range
        // (a surface seen at a grazing angle changes depth fast across a pixel).
        const float z_point = -(b.camera.view * glm::vec4(x, 1.0f)).z;
        const float spread = zmax - zmin;
        if (!surface || spread > float(r) || std::abs(depth - z_point) > tolerance + spread) {
            continue;
        }
        const double dv = std::abs(double(v) - double(a.v[i])) / r;
        if (map) {
            (*map)[i] = float(dv);
        }
        sum_ += dv;
        ++pixels_;
        jumps_ += dv > options_.jump ? 1 : 0;
        histogram_[std::size_t(std::min(double(kBins - 1), std::floor(dv / kBin)))] += 1;
    }
}

CoherenceStats CoherenceMeter::stats() const {
    CoherenceStats s;
    s.frame_pairs = pairs_;
    s.pixels = pixels_;
    s.candidates = candidates_;
    if (pixels_ == 0) {
        return s;
    }
    s.mean = sum_ / double(pixels_);
    s.jump_share = double(jumps_) / double(pixels_);
    // The 95th percentile: the first bin whose cumulative count reaches 95% (its centre).
    const long long target = (95 * pixels_ + 99) / 100;
    long long seen = 0;
    for (int k = 0; k < kBins; ++k) {
        seen += histogram_[std::size_t(k)];
        if (seen >= target) {
            s.p95 = (k + 0.5) * kBin;
            break;
        }
    }
    return s;
}

} // namespace ramus::frame
