#include "geometry/shapes/primitives.h"

#include "geometry/error.h"

#include <Eigen/Geometry>

#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

namespace ramus::geometry {
namespace {

constexpr double kPi = std::numbers::pi;

void require(bool ok, const char* what) {
    if (!ok) {
        throw InvalidInput(what);
    }
}

Mesh to_mesh(const std::vector<Eigen::Vector3d>& v, const std::vector<Eigen::Vector3i>& f) {
    Mesh m;
    m.V.resize(static_cast<Eigen::Index>(v.size()), 3);
    m.F.resize(static_cast<Eigen::Index>(f.size()), 3);
    for (size_t i = 0; i < v.size(); ++i) {
        m.V.row(static_cast<Eigen::Index>(i)) = v[i];
    }
    for (size_t i = 0; i < f.size(); ++i) {
        m.F.row(static_cast<Eigen::Index>(i)) = f[i];
    }
    return m;
}

// One centreline sample: centre c, unit tangent t and in-plane axes (a, b) with a × b = t.
struct Frame {
    Eigen::Vector3d c, t, a, b;
};

// Tube through the frames, ring vertex i at c + r(cos θ_i a + sin θ_i b). Side vertices first
// (ring j vertex i = j·segments + i); caps: inner rings of the start, of the end, then the two
// centres (#V−2 start, #V−1 end).
Mesh build_tube(const std::vector<Frame>& frames, double r, int segments, bool capped,
                int cap_rings) {
    std::vector<Eigen::Vector3d> v;
    std::vector<Eigen::Vector3i> f;
    const int rings = static_cast<int>(frames.size());
    auto ring_point = [&](const Frame& fr, double radius, int i) {
        const double th = 2.0 * kPi * i / segments;
        return Eigen::Vector3d(fr.c + radius * (std::cos(th) * fr.a + std::sin(th) * fr.b));
    };
    for (int j = 0; j < rings; ++j) {
        for (int i = 0; i < segments; ++i) {
            v.push_back(ring_point(frames[j], r, i));
        }
    }
    for (int j = 0; j + 1 < rings; ++j) {
        for (int i = 0; i < segments; ++i) {
            const int i1 = (i + 1) % segments;
            const int a = j * segments + i, b = j * segments + i1;
            const int c = (j + 1) * segments + i1, d = (j + 1) * segments + i;
            f.emplace_back(a, b, c);
            f.emplace_back(a, c, d);
        }
    }
    if (!capped) {
        return to_mesh(v, f);
    }
    const int centre_start = static_cast<int>(v.size()) + 2 * segments * (cap_rings - 1);
    for (int end = 0; end < 2; ++end) {
        const Frame& fr = frames[end == 0 ? 0 : rings - 1];
        const bool outward_plus_t = end == 1; // the start cap faces −t, the end cap +t
        int outer = end == 0 ? 0 : (rings - 1) * segments;
        for (int k = 1; k <= cap_rings; ++k) {
            const bool centre = k == cap_rings;
            const int inner = centre ? centre_start + end : static_cast<int>(v.size());
            if (!centre) {
                for (int i = 0; i < segments; ++i) {
                    v.push_back(ring_point(fr, r * (1.0 - double(k) / cap_rings), i));
                }
            }
            for (int i = 0; i < segments; ++i) {
                const int i1 = (i + 1) % segments;
                const int o0 = outer + i, o1 = outer + i1;
                if (centre) {
                    f.push_back(outward_plus_t ? Eigen::Vector3i(o0, o1, inner)
                                               : Eigen::Vector3i(o0, inner, o1));
                    continue;
                }
                const int q0 = inner + i, q1 = inner + i1;
                if (outward_plus_t) {
                    f.emplace_back(o0, o1, q1);
                    f.emplace_back(o0, q1, q0);
                } else {
                    f.emplace_back(o0, q1, o1);
                    f.emplace_back(o0, q0, q1);
                }
            }
            outer = inner;
        }
    }
    v.push_back(frames.front().c);
    v.push_back(frames.back().c);
    return to_mesh(v, f);
}

} // namespace

Mesh make_icosphere(double radius, int subdivisions) {
    require(radius > 0.0 && std::isfinite(radius), "icosphere radius must be positive");
    require(subdivisions >= 0 && subdivisions <= 9, "icosphere subdivisions must be in [0, 9]");
    const double p = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<Eigen::Vector3d> v = {{-1, p, 0}, {1, p, 0}, {-1, -p, 0}, {1, -p, 0},
                                      {0, -1, p}, {0, 1, p}, {0, -1, -p}, {0, 1, -p},
                                      {p, 0, -1}, {p, 0, 1}, {-p, 0, -1}, {-p, 0, 1}};
    std::vector<Eigen::Vector3i> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                      {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                      {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                      {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (auto& x : v) {
        x.normalize();
    }
    for (int s = 0; s < subdivisions; ++s) {
        std::map<std::pair<int, int>, int> mid;
        auto midpoint = [&](int a, int b) {
            const auto key = std::minmax(a, b);
            const auto it = mid.find(key);
            if (it != mid.end()) {
                return it->second;
            }
            v.push_back((v[a] + v[b]).normalized());
            const int id = static_cast<int>(v.size()) - 1;
            mid.emplace(key, id);
            return id;
        };
        std::vector<Eigen::Vector3i> g;
        g.reserve(f.size() * 4);
        for (const auto& t : f) {
            const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]),
                      ca = midpoint(t[2], t[0]);
            g.emplace_back(t[0], ab, ca);
            g.emplace_back(t[1], bc, ab);
            g.emplace_back(t[2], ca, bc);
            g.emplace_back(ab, bc, ca);
        }
        f = std::move(g);
    }
    for (auto& x : v) {
        x *= radius;
    }
    return to_mesh(v, f);
}

Mesh make_uv_sphere(double radius, int segments, int rings) {
    require(radius > 0.0 && std::isfinite(radius), "sphere radius must be positive");
    require(segments >= 3 && rings >= 2 && segments <= 100000 && rings <= 100000,
            "sphere needs at least 3 segments and 2 rings");
    std::vector<Eigen::Vector3d> v;
    std::vector<Eigen::Vector3i> f;
    v.emplace_back(0, 0, radius);
    for (int k = 1; k < rings; ++k) {
        const double th = kPi * k / rings;
        for (int i = 0; i < segments; ++i) {
            const double ph = 2.0 * kPi * i / segments;
            v.emplace_back(radius * std::sin(th) * std::cos(ph),
                           radius * std::sin(th) * std::sin(ph), radius * std::cos(th));
        }
    }
    v.emplace_back(0, 0, -radius);
    const int south = static_cast<int>(v.size()) - 1;
    auto at = [&](int k, int i) {
        return 1 + (k - 1) * segments + (i % segments);
    };
    for (int i = 0; i < segments; ++i) {
        f.emplace_back(0, at(1, i), at(1, i + 1));
        for (int k = 1; k + 1 < rings; ++k) {
            f.emplace_back(at(k, i), at(k + 1, i), at(k + 1, i + 1));
            f.emplace_back(at(k, i), at(k + 1, i + 1), at(k, i + 1));
        }
        f.emplace_back(south, at(rings - 1, i + 1), at(rings - 1, i));
    }
    return to_mesh(v, f);
}

Mesh make_cylinder(double radius, double height, int segments, int stacks, bool capped,
                   int cap_rings) {
    require(radius > 0.0 && height > 0.0 && std::isfinite(radius) && std::isfinite(height),
            "cylinder radius and height must be positive");
    require(segments >= 3 && stacks >= 1 && segments <= 100000 && stacks <= 100000,
            "cylinder needs at least 3 segments and 1 stack");
    require(cap_rings >= 1 && cap_rings <= 10000, "cylinder needs at least 1 cap ring");
    std::vector<Frame> frames;
    for (int j = 0; j <= stacks; ++j) {
        frames.push_back({Eigen::Vector3d(0, 0, height * j / stacks), Eigen::Vector3d::UnitZ(),
                          Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()});
    }
    return build_tube(frames, radius, segments, capped, cap_rings);
}

Mesh make_torus(double major, double minor, int major_segments, int minor_segments) {
    require(minor > 0.0 && major > minor && std::isfinite(major),
            "torus radii must satisfy 0 < minor < major");
    require(major_segments >= 3 && minor_segments >= 3 && major_segments <= 100000 &&
                minor_segments <= 100000,
            "torus needs at least 3 segments each way");
    std::vector<Eigen::Vector3d> v;
    std::vector<Eigen::Vector3i> f;
    for (int i = 0; i < major_segments; ++i) {
        const double u = 2.0 * kPi * i / major_segments;
        for (int j = 0; j < minor_segments; ++j) {
            const double w = 2.0 * kPi * j / minor_segments;
            v.emplace_back((major + minor * std::cos(w)) * std::cos(u),
                           (major + minor * std::cos(w)) * std::sin(u), minor * std::sin(w));
        }
    }
    auto at = [&](int i, int j) {
        return (i % major_segments) * minor_segments + (j % minor_segments);
    };
    for (int i = 0; i < major_segments; ++i) {
        for (int j = 0; j < minor_segments; ++j) {
            f.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
            f.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
        }
    }
    return to_mesh(v, f);
}

Mesh make_plane_patch(double width, double height, int nx, int ny, double jitter,
                      std::uint32_t seed) {
    require(width > 0.0 && height > 0.0 && std::isfinite(width) && std::isfinite(height),
            "plane patch size must be positive");
    require(nx >= 1 && ny >= 1 && nx <= 100000 && ny <= 100000,
            "plane patch needs at least 1 cell each way");
    require(jitter >= 0.0 && jitter < 0.4, "plane patch jitter must be in [0, 0.4)");
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    std::vector<Eigen::Vector3d> v;
    std::vector<Eigen::Vector3i> f;
    const double dx = width / nx, dy = height / ny;
    for (int j = 0; j <= ny; ++j) {
        for (int i = 0; i <= nx; ++i) {
            Eigen::Vector3d p(dx * i, dy * j, 0.0);
            if (jitter > 0.0 && i > 0 && j > 0 && i < nx && j < ny) {
                p.x() += jitter * dx * uni(rng);
                p.y() += jitter * dy * uni(rng);
            }
            v.push_back(p);
        }
    }
    auto at = [&](int i, int j) {
        return j * (nx + 1) + i;
    };
    for (int j = 0; j < ny; ++j) {
        for (int i = 0; i < nx; ++i) {
            const int a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
            if ((i + j) % 2 == 0) {
                f.emplace_back(a, b, c);
                f.emplace_back(a, c, d);
            } else {
                f.emplace_back(a, b, d);
                f.emplace_back(b, c, d);
            }
        }
    }
    return to_mesh(v, f);
}

Mesh make_bent_tube(double radius, double leg, double bend_radius, double bend_angle, int segments,
                    bool capped, int cap_rings) {
    require(radius > 0.0 && leg > 0.0 && bend_radius > radius && std::isfinite(leg) &&
                std::isfinite(bend_radius),
            "bent tube needs radius > 0, leg > 0 and bend_radius > radius");
    require(bend_angle >= 0.0 && bend_angle <= 1.5 * kPi, "bent tube angle must be in [0, 1.5π]");
    require(segments >= 3 && segments <= 100000, "bent tube needs at least 3 segments");
    require(cap_rings >= 1 && cap_rings <= 10000, "bent tube needs at least 1 cap ring");
    const double ds = 2.0 * kPi * radius / segments;
    const double total = 2.0 * leg + bend_radius * bend_angle;
    require(total / ds < 1e6, "bent tube would have too many rings");
    std::vector<Frame> frames;
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    auto push = [&](const Eigen::Vector3d& c, const Eigen::Vector3d& t) {
        frames.push_back({c, t, z.cross(t), z});
    };
    const int n_leg = std::max(1, static_cast<int>(std::lround(leg / ds)));
    const int n_arc = std::max(1, static_cast<int>(std::lround(bend_radius * bend_angle / ds)));
    for (int k = 0; k < n_leg; ++k) {
        push(Eigen::Vector3d(-leg + leg * k / n_leg, 0, 0), Eigen::Vector3d::UnitX());
    }
    for (int k = 0; k <= n_arc; ++k) {
        const double ph = bend_angle * k / n_arc;
        push(Eigen::Vector3d(bend_radius * std::sin(ph), bend_radius * (1.0 - std::cos(ph)), 0),
             Eigen::Vector3d(std::cos(ph), std::sin(ph), 0));
    }
    const Eigen::Vector3d end = frames.back().c, t = frames.back().t;
    for (int k = 1; k <= n_leg; ++k) {
        push(end + t * (leg * k / n_leg), t);
    }
    return build_tube(frames, radius, segments, capped, cap_rings);
}

} // namespace ramus::geometry
