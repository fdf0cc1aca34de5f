#include "geometry/shapes/implicit_tubes.h"

#include "geometry/error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ramus::geometry {

namespace {

// Polynomial smooth minimum: equals min(a, b) exactly once |a − b| ≥ k, so cones farther than
// the margin never change the value (what makes bucket lists exact near the surface).
double smooth_min(double a, double b, double k) {
    const double h = std::max(k - std::abs(a - b), 0.0) / k;
    return std::min(a, b) - 0.25 * k * h * h;
}

} // namespace

ImplicitTubes::ImplicitTubes(const std::vector<TubeSegment>& segments, double blend, double spacing,
                             int block)
    : spacing_(spacing), block_(block) {
    double max_blend = 0.0;
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    for (std::size_t s = 0; s < segments.size(); ++s) {
        const TubeSegment& seg = segments[s];
        segment_blend_.push_back(blend * seg.radii.front());
        max_blend = std::max(max_blend, segment_blend_.back());
        for (std::size_t i = 0; i + 1 < seg.points.size(); ++i) {
            Cone c{};
            c.a = seg.points[i];
            const Eigen::Vector3d d = seg.points[i + 1] - seg.points[i];
            c.length = d.norm();
            c.axis = d / c.length;
            c.r1 = seg.radii[i];
            c.r2 = seg.radii[i + 1];
            c.sin_t = (c.r1 - c.r2) / c.length;
            c.cos_t = std::sqrt(std::max(0.0, 1.0 - c.sin_t * c.sin_t));
            c.segment = static_cast<int>(s);
            const double r = std::max(c.r1, c.r2);
            c.lo = c.a.cwiseMin(seg.points[i + 1]).array() - r;
            c.hi = c.a.cwiseMax(seg.points[i + 1]).array() + r;
            lo = lo.cwiseMin(c.lo);
            hi = hi.cwiseMax(c.hi);
            cones_.push_back(c);
        }
    }
    // Exactness near the surface needs margin ≥ blend width + a few cells; the skip test for far
    // blocks needs it ≥ a block diagonal.
    const double block_size = block_ * spacing_;
    margin_ = max_blend + block_size * std::sqrt(3.0) + 4.0 * spacing_;
    const double pad = 3.0 * spacing_ + 0.25 * max_blend;
    origin_ = lo.array() - pad;
    const Eigen::Vector3d extent = (hi - lo).array() + 2.0 * pad;
    for (int a = 0; a < 3; ++a) {
        const double n = std::ceil(extent[a] / spacing_) + 1.0;
        if (n > 4096.0) {
            throw InvalidInput("tube tree: sampling grid too large (" +
                               std::to_string(static_cast<long long>(n)) + " points per axis)");
        }
        dims_[a] = static_cast<int>(n);
        buckets_[a] = (dims_[a] + block_ - 1) / block_;
    }
    const std::size_t n_buckets =
        static_cast<std::size_t>(buckets_.x()) * buckets_.y() * buckets_.z();
    if (n_buckets > 50'000'000) {
        throw InvalidInput("tube tree: sampling grid too large");
    }
    // Bucket → cone lists (CSR), cones in segment order.
    std::vector<int> count(n_buckets + 1, 0);
    auto for_each_bucket = [&](const Cone& c, auto&& fn) {
        Eigen::Vector3i b0;
        Eigen::Vector3i b1;
        for (int a = 0; a < 3; ++a) {
            b0[a] = std::clamp(
                static_cast<int>(std::floor((c.lo[a] - margin_ - origin_[a]) / block_size)), 0,
                buckets_[a] - 1);
            b1[a] = std::clamp(
                static_cast<int>(std::floor((c.hi[a] + margin_ - origin_[a]) / block_size)), 0,
                buckets_[a] - 1);
        }
        for (int z = b0.z(); z <= b1.z(); ++z) {
            for (int y = b0.y(); y <= b1.y(); ++y) {
                for (int x = b0.x(); x <= b1.x(); ++x) {
                    fn(x + buckets_.x() * (y + buckets_.y() * z));
                }
            }
        }
    };
    for (const Cone& c : cones_) {
        for_each_bucket(c, [&](int b) { ++count[static_cast<std::size_t>(b) + 1]; });
    }
    for (std::size_t b = 0; b < n_buckets; ++b) {
        count[b + 1] += count[b];
    }
    bucket_start_ = count;
    bucket_cones_.resize(static_cast<std::size_t>(count.back()));
    std::vector<int> fill(count.begin(), count.end() - 1);
    for (std::size_t ci = 0; ci < cones_.size(); ++ci) {
        for_each_bucket(cones_[ci], [&](int b) {
            bucket_cones_[static_cast<std::size_t>(fill[static_cast<std::size_t>(b)]++)] =
                static_cast<int>(ci);
        });
    }
}

double ImplicitTubes::cone_distance(const Cone& c, const Eigen::Vector3d& p) const {
    // In the half-plane (y along the axis, x ≥ 0 radial) the profile is two circles joined by
    // their outer tangent, whose outward normal is n = (sin t, cos t). Points before the normal
    // line through the first tangent point are nearest to sphere 1, points past the one through
    // the second tangent point to sphere 2, the rest to the tangent line.
    const Eigen::Vector3d q = p - c.a;
    const double y = q.dot(c.axis);
    const double x = std::sqrt(std::max(0.0, q.squaredNorm() - y * y));
    const double s = y * c.cos_t - x * c.sin_t; // coordinate along the tangent line
    if (s < 0.0) {
        return std::sqrt(x * x + y * y) - c.r1;
    }
    if (s > c.length * c.cos_t) {
        const double yb = y - c.length;
        return std::sqrt(x * x + yb * yb) - c.r2;
    }
    return y * c.sin_t + x * c.cos_t - c.r1;
}

int ImplicitTubes::bucket_of(const Eigen::Vector3d& p) const {
    const double bs = block_ * spacing_;
    int b[3];
    for (int a = 0; a < 3; ++a) {
        const double t = std::floor((p[a] - origin_[a]) / bs);
        if (!(t >= 0.0) || t >= buckets_[a]) {
            return -1;
        }
        b[a] = static_cast<int>(t);
    }
    return b[0] + buckets_.x() * (b[1] + buckets_.y() * b[2]);
}

double ImplicitTubes::value_in_bucket(const Eigen::Vector3d& p, int bucket) const {
    if (bucket < 0) {
        return margin_;
    }
    const int begin = bucket_start_[static_cast<std::size_t>(bucket)];
    const int end = bucket_start_[static_cast<std::size_t>(bucket) + 1];
    if (begin == end) {
        return margin_;
    }
    double total = std::numeric_limits<double>::infinity();
    int current = -1;
    double seg_min = std::numeric_limits<double>::infinity();
    auto fold = [&]() {
        if (current < 0) {
            return;
        }
        total = std::isinf(total)
                    ? seg_min
                    : smooth_min(total, seg_min, segment_blend_[static_cast<std::size_t>(current)]);
    };
    for (int i = begin; i < end; ++i) {
        const Cone& c =
            cones_[static_cast<std::size_t>(bucket_cones_[static_cast<std::size_t>(i)])];
        if (c.segment != current) {
            fold();
            current = c.segment;
            seg_min = std::numeric_limits<double>::infinity();
        }
        seg_min = std::min(seg_min, cone_distance(c, p));
    }
    fold();
    return std::min(total, margin_);
}

double ImplicitTubes::value(const Eigen::Vector3d& p) const {
    return value_in_bucket(p, bucket_of(p));
}

Eigen::Vector3d ImplicitTubes::gradient(const Eigen::Vector3d& p, double eps) const {
    Eigen::Vector3d g;
    for (int a = 0; a < 3; ++a) {
        Eigen::Vector3d d = Eigen::Vector3d::Zero();
        d[a] = eps;
        g[a] = (value(p + d) - value(p - d)) / (2.0 * eps);
    }
    return g;
}

double ImplicitTubes::local_radius(const Eigen::Vector3d& p) const {
    const int bucket = bucket_of(p);
    double best = std::numeric_limits<double>::infinity();
    double radius = 0.0;
    auto consider = [&](const Cone& c) {
        const double d = cone_distance(c, p);
        if (d < best) {
            best = d;
            const double t = std::clamp((p - c.a).dot(c.axis) / c.length, 0.0, 1.0);
            radius = c.r1 + t * (c.r2 - c.r1);
        }
    };
    if (bucket >= 0 && bucket_start_[static_cast<std::size_t>(bucket)] !=
                           bucket_start_[static_cast<std::size_t>(bucket) + 1]) {
        for (int i = bucket_start_[static_cast<std::size_t>(bucket)];
             i < bucket_start_[static_cast<std::size_t>(bucket) + 1]; ++i) {
            consider(cones_[static_cast<std::size_t>(bucket_cones_[static_cast<std::size_t>(i)])]);
        }
    } else {
        for (const Cone& c : cones_) {
            consider(c);
        }
    }
    return radius;
}

SparseBlockGrid ImplicitTubes::sample(double snap) const {
    SparseBlockGrid grid;
    grid.origin = origin_;
    grid.spacing = spacing_;
    grid.dims = dims_;
    grid.block = block_;
    grid.blocks = buckets_;
    const std::size_t n_buckets =
        static_cast<std::size_t>(buckets_.x()) * buckets_.y() * buckets_.z();
    grid.state.assign(n_buckets, SparseBlockGrid::kOutside);
    const int B = block_;
    const double skip = 0.5 * std::sqrt(3.0) * B * spacing_ + 2.0 * spacing_;
    int slots = 0;
    for (int bz = 0; bz < buckets_.z(); ++bz) {
        for (int by = 0; by < buckets_.y(); ++by) {
            for (int bx = 0; bx < buckets_.x(); ++bx) {
                const int b = bx + buckets_.x() * (by + buckets_.y() * bz);
                if (bucket_start_[static_cast<std::size_t>(b)] ==
                    bucket_start_[static_cast<std::size_t>(b) + 1]) {
                    continue;
                }
                const Eigen::Vector3d centre =
                    origin_ + spacing_ * (Eigen::Vector3d(bx, by, bz) * B +
                                          Eigen::Vector3d::Constant(0.5 * (B - 1)));
                const double fc = value_in_bucket(centre, b);
                if (std::abs(fc) > skip) {
                    grid.state[static_cast<std::size_t>(b)] =
                        fc > 0.0 ? SparseBlockGrid::kOutside : SparseBlockGrid::kInside;
                    continue;
                }
                grid.state[static_cast<std::size_t>(b)] = slots++;
            }
        }
    }
    grid.values.resize(static_cast<std::size_t>(slots) * B * B * B);
    for (int bz = 0; bz < buckets_.z(); ++bz) {
        for (int by = 0; by < buckets_.y(); ++by) {
            for (int bx = 0; bx < buckets_.x(); ++bx) {
                const int b = bx + buckets_.x() * (by + buckets_.y() * bz);
                const int slot = grid.state[static_cast<std::size_t>(b)];
                if (slot < 0) {
                    continue;
                }
                double* out = grid.values.data() + static_cast<std::size_t>(slot) * B * B * B;
                for (int lk = 0; lk < B; ++lk) {
                    for (int lj = 0; lj < B; ++lj) {
                        for (int li = 0; li < B; ++li) {
                            const Eigen::Vector3d p =
                                origin_ +
                                spacing_ * Eigen::Vector3d(bx * B + li, by * B + lj, bz * B + lk);
                            double v = value_in_bucket(p, b);
                            if (std::abs(v) < snap) {
                                v = v < 0.0 ? -snap : snap;
                            }
                            *out++ = v;
                        }
                    }
                }
            }
        }
    }
    return grid;
}

} // namespace ramus::geometry
