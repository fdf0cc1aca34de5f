#include "geometry/shapes/tube_tree.h"

#include "geometry/error.h"
#include "geometry/shapes/implicit_tubes.h"
#include "geometry/shapes/marching_tetrahedra.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <thread>

namespace ramus::geometry {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Marching tetrahedra (Kuhn) yields about this many triangles per (surface area / cell²),
// measured on the fixed shapes; used to pick the cell size for a wanted triangle count.
constexpr double kTrianglesPerCellArea = 3.3;
// The thinnest tube gets at least this many cells per radius (keeps it one clean tube).
constexpr double kMinCellsPerRadius = 1.8;

// Uniform [0, 1) from mt19937 without the implementation-defined std distributions, so the
// shapes and noise are identical on every standard library.
double uniform01(std::mt19937& rng) {
    return (static_cast<double>(rng()) + 0.5) / 4294967296.0;
}

void validate(const std::vector<TubeSegment>& segments, const TubeTreeOptions& options) {
    if (segments.empty()) {
        throw InvalidInput("tube tree: no segments");
    }
    if (segments.size() > 100000) {
        throw InvalidInput("tube tree: too many segments");
    }
    for (std::size_t s = 0; s < segments.size(); ++s) {
        const TubeSegment& seg = segments[s];
        const std::string where = "tube tree: segment " + std::to_string(s) + ": ";
        if (seg.points.size() < 2 || seg.points.size() != seg.radii.size()) {
            throw InvalidInput(where + "needs >= 2 points and one radius per point");
        }
        if ((s == 0) != (seg.parent < 0) || seg.parent >= static_cast<int>(s)) {
            throw InvalidInput(where + "parent must be -1 for segment 0 only, else a lower index");
        }
        for (std::size_t i = 0; i < seg.points.size(); ++i) {
            if (!seg.points[i].allFinite() || !std::isfinite(seg.radii[i]) ||
                !(seg.radii[i] > 0.0)) {
                throw InvalidInput(where + "non-finite point or non-positive radius");
            }
            if (i + 1 < seg.points.size() &&
                !((seg.points[i + 1] - seg.points[i]).norm() >
                  std::abs(seg.radii[i + 1] - seg.radii[i]) * 1.01 + 1e-12)) {
                throw InvalidInput(where + "consecutive points closer than their radius change");
            }
        }
    }
    if (options.target_triangles < 200 || options.target_triangles > 5'000'000) {
        throw InvalidInput("tube tree: target_triangles must be in [200, 5000000]");
    }
    if (!(options.noise >= 0.0) || options.noise > 0.5) {
        throw InvalidInput("tube tree: noise must be in [0, 0.5]");
    }
    if (!(options.blend >= 0.0) || options.blend > 2.0) {
        throw InvalidInput("tube tree: blend must be in [0, 2]");
    }
    if (options.relax_iterations < 0 || options.relax_iterations > 100) {
        throw InvalidInput("tube tree: relax_iterations must be in [0, 100]");
    }
}

// Vertex adjacency (CSR) from faces.
void vertex_neighbours(const Mesh& mesh, std::vector<int>& start, std::vector<int>& adj) {
    const auto n = static_cast<std::size_t>(mesh.V.rows());
    std::vector<std::pair<int, int>> edges;
    edges.reserve(static_cast<std::size_t>(mesh.F.rows()) * 6);
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            const int a = mesh.F(f, k);
            const int b = mesh.F(f, (k + 1) % 3);
            edges.emplace_back(a, b);
            edges.emplace_back(b, a);
        }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    start.assign(n + 1, 0);
    adj.resize(edges.size());
    for (std::size_t e = 0; e < edges.size(); ++e) {
        ++start[static_cast<std::size_t>(edges[e].first) + 1];
        adj[e] = edges[e].second;
    }
    for (std::size_t i = 0; i < n; ++i) {
        start[i + 1] += start[i];
    }
}

// Drops unreferenced vertices (keeps order).
void compact(Mesh& mesh) {
    std::vector<int> remap(static_cast<std::size_t>(mesh.V.rows()), -1);
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            remap[static_cast<std::size_t>(mesh.F(f, k))] = 0;
        }
    }
    int next = 0;
    for (int& r : remap) {
        if (r == 0) {
            r = next++;
        }
    }
    Eigen::MatrixX3d V(next, 3);
    for (std::size_t i = 0; i < remap.size(); ++i) {
        if (remap[i] >= 0) {
            V.row(remap[i]) = mesh.V.row(static_cast<Eigen::Index>(i));
        }
    }
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            mesh.F(f, k) = remap[static_cast<std::size_t>(mesh.F(f, k))];
        }
    }
    mesh.V = std::move(V);
}

int find_root(std::vector<int>& parent, int x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
        parent[static_cast<std::size_t>(x)] =
            parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
        x = parent[static_cast<std::size_t>(x)];
    }
    return x;
}

// Keeps the faces of the largest vertex-connected component.
void keep_largest_component(Mesh& mesh) {
    std::vector<int> parent(static_cast<std::size_t>(mesh.V.rows()));
    std::iota(parent.begin(), parent.end(), 0);
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
        const int a = find_root(parent, mesh.F(f, 0));
        for (int k = 1; k < 3; ++k) {
            const int b = find_root(parent, mesh.F(f, k));
            parent[static_cast<std::size_t>(b)] = a;
        }
    }
    std::map<int, int> faces_per_root;
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
        ++faces_per_root[find_root(parent, mesh.F(f, 0))];
    }
    if (faces_per_root.size() <= 1) {
        return;
    }
    const int best =
        std::max_element(faces_per_root.begin(), faces_per_root.end(),
                         [](const auto& a, const auto& b) { return a.second < b.second; })
            ->first;
    Eigen::MatrixX3i F(faces_per_root[best], 3);
    Eigen::Index out = 0;
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
        if (find_root(parent, mesh.F(f, 0)) == best) {
            F.row(out++) = mesh.F.row(f);
        }
    }
    mesh.F = std::move(F);
    compact(mesh);
}

template <typename Fn>
void parallel_for(Eigen::Index n, Fn&& fn) {
    const unsigned hw = std::max(1u, std::min(4u, std::thread::hardware_concurrency()));
    if (n < 2000 || hw == 1) {
        fn(Eigen::Index{0}, n);
        return;
    }
    std::vector<std::thread> threads;
    const Eigen::Index chunk = (n + hw - 1) / hw;
    for (unsigned t = 0; t < hw; ++t) {
        const Eigen::Index b = t * chunk;
        const Eigen::Index e = std::min(n, b + chunk);
        if (b < e) {
            threads.emplace_back([&fn, b, e] { fn(b, e); });
        }
    }
    for (auto& th : threads) {
        th.join();
    }
}

// Tangential relaxation (uniform Laplacian with the normal component removed) followed by
// Newton projection back onto f = 0: evens out marching-tetrahedra slivers without moving the
// surface.
void relax_and_project(Mesh& mesh, const ImplicitTubes& f, int iterations) {
    const double eps = 0.05 * f.spacing();
    auto project = [&](Eigen::Vector3d p) {
        for (int it = 0; it < 3; ++it) {
            const double v = f.value(p);
            const Eigen::Vector3d g = f.gradient(p, eps);
            const double g2 = g.squaredNorm();
            if (g2 < 1e-4) {
                break;
            }
            p -= v * g / g2;
            if (std::abs(v) < 1e-6 * f.spacing()) {
                break;
            }
        }
        return p;
    };
    std::vector<int> start;
    std::vector<int> adj;
    vertex_neighbours(mesh, start, adj);
    Eigen::MatrixX3d next = mesh.V;
    for (int iter = 0; iter <= iterations; ++iter) {
        const bool relax = iter < iterations;
        parallel_for(mesh.V.rows(), [&](Eigen::Index b, Eigen::Index e) {
            for (Eigen::Index i = b; i < e; ++i) {
                Eigen::Vector3d p = mesh.V.row(i).transpose();
                if (relax) {
                    Eigen::Vector3d c = Eigen::Vector3d::Zero();
                    const int s0 = start[static_cast<std::size_t>(i)];
                    const int s1 = start[static_cast<std::size_t>(i) + 1];
                    for (int k = s0; k < s1; ++k) {
                        c += mesh.V.row(adj[static_cast<std::size_t>(k)]).transpose();
                    }
                    c /= std::max(1, s1 - s0);
                    Eigen::Vector3d n = f.gradient(p, eps);
                    const double nn = n.norm();
                    Eigen::Vector3d d = c - p;
                    if (nn > 1e-2) {
                        n /= nn;
                        d -= d.dot(n) * n;
                    }
                    p += 0.6 * d;
                }
                next.row(i) = project(p).transpose();
            }
        });
        mesh.V.swap(next);
    }
}

double mean_edge_length(const Mesh& mesh) {
    double sum = 0.0;
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            sum += (mesh.V.row(mesh.F(f, k)) - mesh.V.row(mesh.F(f, (k + 1) % 3))).norm();
        }
    }
    return sum / std::max<double>(1.0, 3.0 * static_cast<double>(mesh.F.rows()));
}

// Cuts away the part of the surface beyond the plane through `centre` with normal `normal`,
// within `reach` of the centre (the tip there), leaving one planar boundary loop.
void clip_end(Mesh& mesh, const Eigen::Vector3d& centre, const Eigen::Vector3d& normal,
              double reach, double min_offset) {
    const Eigen::Index nv = mesh.V.rows();
    std::vector<double> s(static_cast<std::size_t>(nv));
    std::vector<char> removed(static_cast<std::size_t>(nv), 0);
    for (Eigen::Index i = 0; i < nv; ++i) {
        Eigen::Vector3d p = mesh.V.row(i).transpose();
        if ((p - centre).norm() > reach) {
            s[static_cast<std::size_t>(i)] = -1.0;
            continue;
        }
        double d = (p - centre).dot(normal);
        // Keep vertices off the plane so no cut triangle is a sliver.
        if (std::abs(d) < min_offset) {
            const double target = d < 0.0 ? -min_offset : min_offset;
            p += (target - d) * normal;
            mesh.V.row(i) = p.transpose();
            d = target;
        }
        s[static_cast<std::size_t>(i)] = d;
        removed[static_cast<std::size_t>(i)] = d > 0.0 ? 1 : 0;
    }
    std::map<std::pair<int, int>, int> cut_vertex;
    std::vector<Eigen::Vector3d> added;
    auto cut = [&](int a, int b) {
        const auto key = std::minmax(a, b);
        const auto [it, inserted] = cut_vertex.try_emplace(
            key, static_cast<int>(nv + static_cast<Eigen::Index>(added.size())));
        if (inserted) {
            const double sa = s[static_cast<std::size_t>(a)];
            const double sb = s[static_cast<std::size_t>(b)];
            if (!(sa * sb < 0.0)) {
                throw InvalidInput("tube tree: an open end's clipping plane meets another tube");
            }
            const double t = sa / (sa - sb);
            added.push_back(mesh.V.row(a).transpose() +
                            t * (mesh.V.row(b) - mesh.V.row(a)).transpose());
        }
        return it->second;
    };
    std::vector<Eigen::Vector3i> faces;
    faces.reserve(static_cast<std::size_t>(mesh.F.rows()));
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
        const int v[3] = {mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)};
        const int n_removed = removed[static_cast<std::size_t>(v[0])] +
                              removed[static_cast<std::size_t>(v[1])] +
                              removed[static_cast<std::size_t>(v[2])];
        if (n_removed == 0) {
            faces.emplace_back(v[0], v[1], v[2]);
            continue;
        }
        if (n_removed == 3) {
            continue;
        }
        // Rotate so that the odd one out (the lone removed or the lone kept vertex) is first.
        const bool lone_removed = n_removed == 1;
        int r = 0;
        while ((removed[static_cast<std::size_t>(v[r])] != 0) != lone_removed) {
            ++r;
        }
        const int a = v[r];
        const int b = v[(r + 1) % 3];
        const int c = v[(r + 2) % 3];
        if (lone_removed) {
            const int pab = cut(a, b);
            const int pca = cut(c, a);
            faces.emplace_back(pab, b, c);
            faces.emplace_back(pab, c, pca);
        } else {
            faces.emplace_back(a, cut(a, b), cut(c, a));
        }
    }
    Eigen::MatrixX3d V(nv + static_cast<Eigen::Index>(added.size()), 3);
    V.topRows(nv) = mesh.V;
    for (std::size_t i = 0; i < added.size(); ++i) {
        V.row(nv + static_cast<Eigen::Index>(i)) = added[i].transpose();
    }
    mesh.V = std::move(V);
    mesh.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
    for (std::size_t i = 0; i < faces.size(); ++i) {
        mesh.F.row(static_cast<Eigen::Index>(i)) = faces[i].transpose();
    }
    compact(mesh);
}

double signed_volume(const Mesh& mesh) {
    double vol = 0.0;
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
        const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0));
        const Eigen::Vector3d b = mesh.V.row(mesh.F(f, 1));
        const Eigen::Vector3d c = mesh.V.row(mesh.F(f, 2));
        vol += a.dot(b.cross(c));
    }
    return vol / 6.0;
}

double estimated_area(const std::vector<TubeSegment>& segments) {
    double area = 0.0;
    for (const TubeSegment& seg : segments) {
        for (std::size_t i = 0; i + 1 < seg.points.size(); ++i) {
            const double l = (seg.points[i + 1] - seg.points[i]).norm();
            area += kPi * (seg.radii[i] + seg.radii[i + 1]) * l;
        }
    }
    // Tips: the two hemispheres of each segment's ends overlap its neighbours; count one sphere.
    area += 4.0 * kPi * segments.front().radii.front() * segments.front().radii.front();
    return area;
}

Eigen::Vector3d end_direction(const TubeSegment& seg, bool at_start) {
    const Eigen::Vector3d d = at_start ? (seg.points[0] - seg.points[1])
                                       : (seg.points.back() - seg.points[seg.points.size() - 2]);
    return d.normalized();
}

// A polyline from a to b bowed sideways by `bow` (along `side`) at its middle, radii linear.
TubeSegment bowed(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double ra, double rb,
                  const Eigen::Vector3d& side, double bow, int parent, int n = 9) {
    TubeSegment seg;
    seg.parent = parent;
    for (int i = 0; i < n; ++i) {
        const double t = static_cast<double>(i) / (n - 1);
        seg.points.push_back(a + t * (b - a) + bow * std::sin(kPi * t) * side);
        seg.radii.push_back(ra + t * (rb - ra));
    }
    return seg;
}

} // namespace

std::vector<TubeSegment> tube_shape_segments(TubeShape shape) {
    const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
    const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
    std::vector<TubeSegment> s;
    switch (shape) {
    case TubeShape::y: {
        const Eigen::Vector3d j(0, 0, 6);
        s.push_back(bowed({0, 0, 0}, j, 1.0, 1.0, x, 0.0, -1, 7));
        s.push_back(bowed(j, {-3.6, 0, 11}, 0.72, 0.66, y, 0.4, 0));
        s.push_back(bowed(j, {3.4, 0, 11.5}, 0.7, 0.62, y, -0.4, 0));
        break;
    }
    case TubeShape::binary3: {
        const Eigen::Vector3d j0(0, 0, 6);
        const Eigen::Vector3d jl(-3.5, 0, 10.5);
        const Eigen::Vector3d jr(3.5, 0, 10.5);
        s.push_back(bowed({0, 0, 0}, j0, 1.0, 0.95, x, 0.0, -1, 7));
        s.push_back(bowed(j0, jl, 0.75, 0.72, y, 0.3, 0));
        s.push_back(bowed(j0, jr, 0.75, 0.72, y, -0.3, 0));
        s.push_back(bowed(jl, jl + Eigen::Vector3d(-1.3, 2.8, 3.6), 0.55, 0.5, x, 0.3, 1));
        s.push_back(bowed(jl, jl + Eigen::Vector3d(-1.3, -2.8, 3.6), 0.55, 0.5, x, 0.3, 1));
        s.push_back(bowed(jr, jr + Eigen::Vector3d(1.3, 2.8, 3.6), 0.55, 0.5, x, -0.3, 2));
        s.push_back(bowed(jr, jr + Eigen::Vector3d(1.3, -2.8, 3.6), 0.55, 0.5, x, -0.3, 2));
        break;
    }
    case TubeShape::wide_trunk: {
        const Eigen::Vector3d j(0, 0, 9);
        s.push_back(bowed({0, 0, 0}, j, 2.5, 2.4, x, 0.0, -1, 7));
        s.push_back(bowed(j, {-5.5, 0, 15}, 0.6, 0.55, y, 0.5, 0, 11));
        s.push_back(bowed(j, {5.0, 0.5, 15.5}, 0.5, 0.45, y, -0.5, 0, 11));
        break;
    }
    case TubeShape::bent: {
        TubeSegment seg;
        const double bend = 120.0 * kPi / 180.0;
        const double R = 6.0;
        for (int i = 0; i <= 24; ++i) {
            const double a = bend * i / 24.0;
            seg.points.emplace_back(R - R * std::cos(a), 0.0, R * std::sin(a));
            seg.radii.push_back(1.0 - 0.3 * i / 24.0);
        }
        s.push_back(seg);
        break;
    }
    }
    return s;
}

TubeTree make_tube_tree(std::vector<TubeSegment> segments, const TubeTreeOptions& options) {
    validate(segments, options);
    TubeTree tree;
    tree.segments = std::move(segments);
    const auto& segs = tree.segments;

    // Ground truth: root, tips (leaf ends), junctions (a parent's last point).
    std::vector<std::vector<int>> children(segs.size());
    for (std::size_t s = 1; s < segs.size(); ++s) {
        children[static_cast<std::size_t>(segs[s].parent)].push_back(static_cast<int>(s));
    }
    const TubeSegment& trunk = segs.front();
    tree.root.direction = end_direction(trunk, true);
    tree.root.radius = trunk.radii.front();
    tree.root.position = trunk.points.front() + tree.root.radius * tree.root.direction;
    tree.root.segment = 0;
    for (std::size_t s = 0; s < segs.size(); ++s) {
        if (children[s].empty()) {
            TubeEnd tip;
            tip.direction = end_direction(segs[s], false);
            tip.radius = segs[s].radii.back();
            tip.position = segs[s].points.back() + tip.radius * tip.direction;
            tip.segment = static_cast<int>(s);
            tree.tips.push_back(tip);
        } else {
            TubeJunction j;
            j.position = segs[s].points.back();
            j.radius = segs[s].radii.back();
            j.parent = static_cast<int>(s);
            j.children = children[s];
            tree.junctions.push_back(j);
        }
    }
    const int n_ends = 1 + static_cast<int>(tree.tips.size());
    std::vector<char> open(static_cast<std::size_t>(n_ends), 0);
    if (!options.open_end_indices.empty()) {
        for (int e : options.open_end_indices) {
            if (e < 0 || e >= n_ends) {
                throw InvalidInput("tube tree: open end index " + std::to_string(e) +
                                   " out of range");
            }
            open[static_cast<std::size_t>(e)] = 1;
        }
    } else if (options.ends == TubeEnds::open) {
        std::fill(open.begin(), open.end(), 1);
    } else if (options.ends == TubeEnds::mixed) {
        for (int e = 0; e < n_ends; ++e) {
            open[static_cast<std::size_t>(e)] = (e == 0 || e % 2 == 1) ? 1 : 0;
        }
    }

    double r_min = std::numeric_limits<double>::infinity();
    for (const TubeSegment& seg : segs) {
        r_min = std::min(r_min, *std::min_element(seg.radii.begin(), seg.radii.end()));
    }
    const double area = estimated_area(segs);
    double h = std::sqrt(kTrianglesPerCellArea * area / options.target_triangles);
    h = std::min(h, r_min / kMinCellsPerRadius);

    Mesh mesh;
    std::unique_ptr<ImplicitTubes> field;
    for (int attempt = 0; attempt < 2; ++attempt) {
        field = std::make_unique<ImplicitTubes>(segs, options.blend, h);
        mesh = marching_tetrahedra(field->sample(0.12 * h));
        const double ratio = static_cast<double>(mesh.F.rows()) / options.target_triangles;
        if (mesh.F.rows() == 0) {
            throw InvalidInput("tube tree: polygonization produced no triangles");
        }
        if (attempt == 1 || (ratio > 0.85 && ratio < 1.15) ||
            (ratio < 1.0 && h >= r_min / kMinCellsPerRadius)) {
            break;
        }
        const double next = std::min(h * std::sqrt(ratio), r_min / kMinCellsPerRadius);
        if (std::abs(next - h) < 1e-3 * h) {
            break;
        }
        h = next;
    }
    tree.grid_spacing = h;
    keep_largest_component(mesh);
    relax_and_project(mesh, *field, options.relax_iterations);

    const double edge = mean_edge_length(mesh);
    auto clip = [&](TubeEnd& end, const Eigen::Vector3d& centre_line_end) {
        end.open = true;
        end.position = centre_line_end - 0.3 * end.radius * end.direction;
        clip_end(mesh, end.position, end.direction, 2.5 * end.radius, 0.2 * edge);
    };
    if (open[0] != 0) {
        clip(tree.root, trunk.points.front());
    }
    for (std::size_t t = 0; t < tree.tips.size(); ++t) {
        if (open[t + 1] != 0) {
            clip(tree.tips[t], segs[static_cast<std::size_t>(tree.tips[t].segment)].points.back());
        }
    }

    tree.local_radius.resize(mesh.V.rows());
    for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) {
        tree.local_radius[i] = field->local_radius(mesh.V.row(i).transpose());
    }
    if (options.noise > 0.0) {
        std::mt19937 rng(options.seed);
        for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) {
            Eigen::Vector3d d;
            do {
                d = Eigen::Vector3d(uniform01(rng), uniform01(rng), uniform01(rng)) * 2.0 -
                    Eigen::Vector3d::Ones();
            } while (d.squaredNorm() > 1.0);
            mesh.V.row(i) += (options.noise * tree.local_radius[i] * d).transpose();
        }
    }
    if (signed_volume(mesh) < 0.0) {
        mesh.F.col(1).swap(mesh.F.col(2));
    }
    tree.mesh = std::move(mesh);
    return tree;
}

TubeTree make_tube_tree(TubeShape shape, const TubeTreeOptions& options) {
    return make_tube_tree(tube_shape_segments(shape), options);
}

namespace {

// Rotates v about the unit axis by angle (Rodrigues).
Eigen::Vector3d rotate(const Eigen::Vector3d& v, const Eigen::Vector3d& axis, double angle) {
    return Eigen::AngleAxisd(angle, axis) * v;
}

Eigen::Vector3d any_perpendicular(const Eigen::Vector3d& d) {
    const Eigen::Vector3d a =
        std::abs(d.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    return d.cross(a).normalized();
}

// Closest distance between segments p0p1 and q0q1 (sampled; adequate for a collision check).
double segment_distance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                        const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) {
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= 8; ++i) {
        const Eigen::Vector3d p = p0 + (p1 - p0) * (i / 8.0);
        const Eigen::Vector3d d = q1 - q0;
        const double t = std::clamp((p - q0).dot(d) / std::max(d.squaredNorm(), 1e-30), 0.0, 1.0);
        best = std::min(best, (p - q0 - t * d).norm());
    }
    return best;
}

// Does `seg` come closer than the sum of radii (+ margin) to any segment that is neither itself,
// its parent, its sibling's start nor its children?
bool collides(const std::vector<TubeSegment>& segs, const TubeSegment& seg) {
    for (std::size_t o = 0; o < segs.size(); ++o) {
        const TubeSegment& other = segs[o];
        if (static_cast<int>(o) == seg.parent) {
            continue;
        }
        const bool sibling = other.parent == seg.parent;
        for (std::size_t i = 0; i + 1 < seg.points.size(); ++i) {
            if (sibling && i < seg.points.size() / 2) {
                continue; // siblings share the junction
            }
            for (std::size_t k = 0; k + 1 < other.points.size(); ++k) {
                if (sibling && k < other.points.size() / 2) {
                    continue;
                }
                const double gap = 1.8 * (seg.radii[i] + other.radii[k]);
                if (segment_distance(seg.points[i], seg.points[i + 1], other.points[k],
                                     other.points[k + 1]) < gap) {
                    return true;
                }
            }
        }
    }
    return false;
}

} // namespace

TubeTree make_demo_vessel_tree(std::uint32_t seed) {
    std::mt19937 rng(seed);
    auto uniform = [&](double lo, double hi) {
        return lo + (hi - lo) * uniform01(rng);
    };
    std::vector<TubeSegment> segs;
    // One gently curved branch: its direction turns at a constant rate about a random
    // perpendicular axis, the radius tapers by 6%.
    auto grow = [&](const Eigen::Vector3d& start, Eigen::Vector3d dir, double radius, double length,
                    int parent) {
        TubeSegment seg;
        seg.parent = parent;
        const int n = 10;
        const Eigen::Vector3d axis = rotate(any_perpendicular(dir), dir, uniform(0.0, 2.0 * kPi));
        const double turn = uniform(-0.35, 0.35) / (n - 1);
        Eigen::Vector3d p = start;
        for (int i = 0; i < n; ++i) {
            seg.points.push_back(p);
            seg.radii.push_back(radius * (1.0 - 0.06 * i / (n - 1)));
            p += dir * (length / (n - 1));
            dir = rotate(dir, axis, turn).normalized();
        }
        return seg;
    };
    segs.push_back(grow({0, 0, 0}, Eigen::Vector3d::UnitZ(), 2.0, 14.0, -1));
    // Breadth-first branching: level 1..3, each parent splits in a plane turned ~90° from its own.
    struct Pending {
        int segment;
        int level;
        Eigen::Vector3d plane_axis;
    };
    std::vector<Pending> queue{{0, 0, Eigen::Vector3d::UnitX()}};
    for (std::size_t q = 0; q < queue.size(); ++q) {
        const Pending item = queue[q];
        if (item.level >= 3) {
            continue;
        }
        const TubeSegment parent = segs[static_cast<std::size_t>(item.segment)];
        const Eigen::Vector3d dir = end_direction(parent, false);
        Eigen::Vector3d side = (item.plane_axis - item.plane_axis.dot(dir) * dir);
        side = side.norm() > 1e-6 ? side.normalized() : any_perpendicular(dir);
        const double r = parent.radii.back();
        const double length = (parent.points.back() - parent.points.front()).norm() * 0.74;
        for (int c = 0; c < 2; ++c) {
            const double ratio = c == 0 ? 0.82 : 0.76;
            TubeSegment child;
            for (int attempt = 0; attempt < 12; ++attempt) {
                const double angle = uniform(0.42, 0.7) * (c == 0 ? 1.0 : -1.0);
                const Eigen::Vector3d bend_axis = dir.cross(side).normalized();
                const Eigen::Vector3d cdir =
                    rotate(rotate(dir, bend_axis, angle), dir, uniform(-0.25, 0.25));
                child = grow(parent.points.back(), cdir.normalized(), r * ratio,
                             length * uniform(0.85, 1.1), item.segment);
                if (!collides(segs, child)) {
                    break;
                }
            }
            segs.push_back(child);
            const Eigen::Vector3d next_axis =
                rotate(side, end_direction(child, false), kPi / 2 + uniform(-0.3, 0.3));
            queue.push_back({static_cast<int>(segs.size()) - 1, item.level + 1, next_axis});
        }
    }
    TubeTreeOptions options;
    options.target_triangles = 45000;
    return make_tube_tree(std::move(segs), options);
}

} // namespace ramus::geometry
