#include "geometry/features/root_detection.h"

#include "geometry/error.h"
#include "geometry/features/mesh_graph.h"
#include "geometry/operators/triangle_geometry.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <thread>
#include <unordered_map>

#ifndef RAMUS_HAVE_NANOFLANN
#error "root detection needs nanoflann (Debian: libnanoflann-dev)"
#endif
#include <nanoflann.hpp>

namespace ramus::geometry {

namespace {

using Clock = std::chrono::steady_clock;
using features_detail::VertexGraph;

double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// nanoflann adaptor over the rows of a #V×3 matrix.
struct PointRows {
    const Eigen::MatrixX3d* P;
    [[nodiscard]] std::size_t kdtree_get_point_count() const {
        return static_cast<std::size_t>(P->rows());
    }
    [[nodiscard]] double kdtree_get_pt(std::size_t i, std::size_t d) const {
        return (*P)(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(d));
    }
    template <class Box>
    bool kdtree_get_bbox(Box& /*bb*/) const {
        return false;
    }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointRows>,
                                                   PointRows, 3, std::uint32_t>;
using Matches = std::vector<std::pair<std::uint32_t, double>>;

int find(std::vector<int>& parent, int x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
        parent[static_cast<std::size_t>(x)] =
            parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
        x = parent[static_cast<std::size_t>(x)];
    }
    return x;
}

void unite(std::vector<int>& parent, int a, int b) {
    a = find(parent, a);
    b = find(parent, b);
    if (a != b) {
        parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
    }
}

template <typename Fn>
void parallel_ranges(Eigen::Index n, int threads, Fn&& fn) {
    int t =
        threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    t = std::clamp(t, 1, 8);
    if (n < 4096 || t == 1) {
        fn(Eigen::Index{0}, n);
        return;
    }
    std::vector<std::thread> pool;
    const Eigen::Index chunk = (n + t - 1) / t;
    for (int i = 0; i < t; ++i) {
        const Eigen::Index b = i * chunk;
        const Eigen::Index e = std::min(n, b + chunk);
        if (b < e) {
            pool.emplace_back([&fn, b, e] { fn(b, e); });
        }
    }
    for (auto& th : pool) {
        th.join();
    }
}

void validate(const Mesh& mesh, const RootDetectionOptions& o) {
    if (mesh.V.rows() == 0 || mesh.F.rows() == 0) {
        throw InvalidInput("root detection: mesh has no vertices or no triangles");
    }
    if (!mesh.V.allFinite()) {
        throw InvalidInput("root detection: non-finite vertex coordinates");
    }
    if (!(o.k > 0.0 && o.k <= 100.0) ||
        !(o.half_space_tolerance >= 0.0 && o.half_space_tolerance < 1.0) ||
        o.min_cluster_size < 1 || o.verify_scales < 0 || o.verify_scales > 10 ||
        !(o.verify_radius >= 0.0 && o.verify_radius <= 20.0) ||
        !(o.curvature_radius > 0.0 && o.curvature_radius <= 20.0) || o.threads < 0) {
        throw InvalidInput("root detection: invalid options");
    }
}

// The paper's sphere test at p with radius² r2: true when every point within the ball lies in
// the half space of the plane through p whose normal points to the farthest of them (within
// tol). `outward` gets −n̂.
bool sphere_test(const KdTree& tree, const Eigen::MatrixX3d& P, const Eigen::Vector3d& p, double r2,
                 double tol, Matches& matches, Eigen::Vector3d* outward) {
    const nanoflann::SearchParams params(32, 0.0f, false);
    matches.clear();
    tree.radiusSearch(p.data(), r2, matches, params);
    if (matches.size() < 3) {
        return false;
    }
    std::uint32_t far = matches.front().first;
    double far_d = -1.0;
    for (const auto& [j, d] : matches) {
        if (d > far_d) {
            far_d = d;
            far = j;
        }
    }
    if (!(far_d > 0.0)) {
        return false;
    }
    const Eigen::Vector3d nrm = (P.row(far).transpose() - p) / std::sqrt(far_d);
    for (const auto& [j, d] : matches) {
        if ((P.row(j).transpose() - p).dot(nrm) < -tol) {
            return false;
        }
    }
    if (outward != nullptr) {
        *outward = -nrm;
    }
    return true;
}

} // namespace

RootDetection detect_root(const Mesh& mesh, const RootDetectionOptions& options) {
    validate(mesh, options);
    const auto t_total = Clock::now();
    RootDetection out;
    const Eigen::Index n = mesh.V.rows();
    const VertexGraph graph = features_detail::vertex_graph(mesh.F, n);
    const std::vector<std::vector<int>> loops = features_detail::boundary_loops(mesh.F, n);
    const double diagonal = (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).norm();

    // 1. Contraction.
    auto t0 = Clock::now();
    ContractionResult contraction = contract_mesh(mesh, options.contraction);
    out.contracted = std::move(contraction.positions);
    out.contraction_iterations = contraction.iterations;
    out.timings.contraction_ms = ms_since(t0);
    const Eigen::MatrixX3d& P = out.contracted;

    // 2. Sphere test.
    t0 = Clock::now();
    const double edge = features_detail::mean_edge_length(P, graph);
    const double r = std::max(options.k * edge, 1e-9 * diagonal);
    out.sphere_radius = r;
    const double r2 = r * r;
    const double tol = options.half_space_tolerance * r;
    PointRows rows{&P};
    KdTree tree(3, rows, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    tree.buildIndex();
    out.candidates.assign(static_cast<std::size_t>(n), 0);
    Eigen::MatrixX3d outward = Eigen::MatrixX3d::Zero(n, 3); // −n̂_i of candidates
    parallel_ranges(n, options.threads, [&](Eigen::Index b, Eigen::Index e) {
        Matches matches;
        for (Eigen::Index i = b; i < e; ++i) {
            if (graph.degree(static_cast<int>(i)) == 0) {
                continue;
            }
            Eigen::Vector3d dir;
            if (sphere_test(tree, P, P.row(i).transpose(), r2, tol, matches, &dir)) {
                out.candidates[static_cast<std::size_t>(i)] = 1;
                outward.row(i) = dir.transpose();
            }
        }
    });

    // 3. Clusters: candidate components on the mesh, joined within r in contracted space.
    std::vector<int> parent(static_cast<std::size_t>(n));
    std::iota(parent.begin(), parent.end(), 0);
    std::vector<int> cand;
    for (Eigen::Index i = 0; i < n; ++i) {
        if (out.candidates[static_cast<std::size_t>(i)] != 0) {
            cand.push_back(static_cast<int>(i));
        }
    }
    {
        Matches matches;
        nanoflann::SearchParams params(32, 0.0f, false);
        for (const int i : cand) {
            for (int k = graph.start[static_cast<std::size_t>(i)];
                 k < graph.start[static_cast<std::size_t>(i) + 1]; ++k) {
                const int j = graph.adj[static_cast<std::size_t>(k)];
                if (out.candidates[static_cast<std::size_t>(j)] != 0) {
                    unite(parent, i, j);
                }
            }
            matches.clear();
            const Eigen::Vector3d p = P.row(i).transpose(); // rows are not contiguous
            tree.radiusSearch(p.data(), r2, matches, params);
            for (const auto& [j, d] : matches) {
                if (out.candidates[j] != 0) {
                    unite(parent, i, static_cast<int>(j));
                }
            }
        }
    }
    std::unordered_map<int, std::vector<int>> clusters;
    for (const int i : cand) {
        clusters[find(parent, i)].push_back(i);
    }
    // Contracted boundary points: candidates next to a loop are that loop's open end.
    std::vector<char> on_boundary(static_cast<std::size_t>(n), 0);
    for (const auto& loop : loops) {
        for (const int v : loop) {
            on_boundary[static_cast<std::size_t>(v)] = 1;
        }
    }
    std::vector<int> boundary_vertices;
    for (Eigen::Index i = 0; i < n; ++i) {
        if (on_boundary[static_cast<std::size_t>(i)] != 0) {
            boundary_vertices.push_back(static_cast<int>(i));
        }
    }
    std::vector<std::vector<int>> vertex_faces(static_cast<std::size_t>(n));
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            vertex_faces[static_cast<std::size_t>(mesh.F(f, k))].push_back(static_cast<int>(f));
        }
    }
    std::vector<int> roots;
    for (const auto& [root, members] : clusters) {
        roots.push_back(root);
    }
    std::sort(roots.begin(), roots.end()); // deterministic order
    Matches matches;
    nanoflann::SearchParams params(32, 0.0f, false);
    for (const int root : roots) {
        const std::vector<int>& members = clusters[root];
        if (static_cast<int>(members.size()) < options.min_cluster_size) {
            continue;
        }
        bool at_loop = false;
        for (const int m : members) {
            if (on_boundary[static_cast<std::size_t>(m)] != 0) {
                at_loop = true;
                break;
            }
        }
        for (std::size_t a = 0; !at_loop && a < members.size(); ++a) {
            for (const int b : boundary_vertices) {
                if ((P.row(members[a]) - P.row(b)).squaredNorm() < 4.0 * r2) {
                    at_loop = true;
                    break;
                }
            }
        }
        if (at_loop) {
            continue;
        }
        Eigen::Vector3d d = Eigen::Vector3d::Zero();
        for (const int m : members) {
            d += outward.row(m).transpose();
        }
        if (!(d.norm() > 0.0)) {
            continue;
        }
        d.normalize();
        // The tip: the most extreme member whose mesh neighbours contracted next to it (a
        // vertex thrown off by a degenerate step has its neighbours far away).
        int tip = -1;
        for (const int m : members) {
            bool coherent = true;
            for (int k = graph.start[static_cast<std::size_t>(m)];
                 coherent && k < graph.start[static_cast<std::size_t>(m) + 1]; ++k) {
                const int u = graph.adj[static_cast<std::size_t>(k)];
                coherent = (P.row(u) - P.row(m)).squaredNorm() <= 100.0 * r2;
            }
            if (coherent && (tip < 0 || P.row(m).dot(d) > P.row(tip).dot(d))) {
                tip = m;
            }
        }
        if (tip < 0) {
            continue;
        }
        const Eigen::Vector3d c = P.row(tip).transpose();
        // Representative: the original vertex on the tip's axis, among those whose contracted
        // points lie near the tip.
        matches.clear();
        tree.radiusSearch(c.data(), 4.0 * r2, matches, params);
        int best = tip;
        double best_score = -std::numeric_limits<double>::infinity();
        double radius_sum = 0.0;
        for (const auto& [j, dist2] : matches) {
            const Eigen::Vector3d x = mesh.V.row(j).transpose();
            const double along = (x - c).dot(d);
            const double perp = ((x - c) - along * d).norm();
            const double score = along - perp;
            if (score > best_score) {
                best_score = score;
                best = static_cast<int>(j);
            }
            radius_sum += (x - P.row(j).transpose()).norm();
        }
        const double local_radius =
            matches.empty() ? 0.0 : radius_sum / static_cast<double>(matches.size());
        bool verified = true;
        for (int sc = 2; verified && sc <= 1 + options.verify_scales; ++sc) {
            verified = sphere_test(tree, P, c, sc * sc * r2, sc * tol, matches, nullptr);
        }
        const double rv = options.verify_radius * local_radius;
        if (verified && rv > r) {
            verified = sphere_test(tree, P, c, rv * rv, tol * rv / r, matches, nullptr);
        }
        if (!verified) {
            continue;
        }
        Endpoint ep;
        ep.vertex = best;
        ep.position = mesh.V.row(best).transpose();
        ep.kind = EndpointKind::cap;
        ep.radius = local_radius;
        ep.support = static_cast<int>(members.size());
        out.endpoints.push_back(ep);
    }
    for (const auto& loop : loops) {
        Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
        double length = 0.0;
        for (std::size_t i = 0; i < loop.size(); ++i) {
            const Eigen::Vector3d a = mesh.V.row(loop[i]).transpose();
            const Eigen::Vector3d b = mesh.V.row(loop[(i + 1) % loop.size()]).transpose();
            const double l = (b - a).norm();
            centroid += 0.5 * l * (a + b);
            length += l;
        }
        centroid = length > 0.0 ? Eigen::Vector3d(centroid / length)
                                : Eigen::Vector3d(mesh.V.row(loop.front()).transpose());
        Endpoint ep;
        ep.kind = EndpointKind::loop;
        double nearest = std::numeric_limits<double>::infinity();
        double radius = 0.0;
        for (const int v : loop) {
            const double dv = (mesh.V.row(v).transpose() - centroid).norm();
            radius += dv;
            if (dv < nearest) {
                nearest = dv;
                ep.vertex = v;
            }
        }
        ep.radius = radius / static_cast<double>(loop.size());
        ep.position = mesh.V.row(ep.vertex).transpose();
        ep.support = static_cast<int>(loop.size());
        out.endpoints.push_back(ep);
    }
    out.timings.sphere_test_ms = ms_since(t0);

    // 4. Root.
    t0 = Clock::now();
    const double original_edge = features_detail::mean_edge_length(mesh.V, graph);
    bool any_loop = false;
    bool any_cap = false;
    for (const Endpoint& ep : out.endpoints) {
        (ep.kind == EndpointKind::cap ? any_cap : any_loop) = true;
    }
    for (Endpoint& ep : out.endpoints) {
        if (ep.kind == EndpointKind::cap || any_cap) {
            const double radius =
                std::max(options.curvature_radius * ep.radius, 2.0 * original_edge);
            ep.mean_curvature = features_detail::averaged_mean_curvature(
                mesh, graph, vertex_faces, on_boundary, ep.vertex, radius);
        }
    }
    out.timings.curvature_ms = ms_since(t0);
    for (std::size_t e = 0; e < out.endpoints.size(); ++e) {
        const Endpoint& ep = out.endpoints[e];
        if (out.root < 0) {
            out.root = static_cast<int>(e);
            continue;
        }
        const Endpoint& best = out.endpoints[static_cast<std::size_t>(out.root)];
        const bool better =
            any_cap ? ep.mean_curvature < best.mean_curvature : ep.radius > best.radius;
        if (better) {
            out.root = static_cast<int>(e);
        }
    }
    if (out.root >= 0) {
        out.root_vertex = out.endpoints[static_cast<std::size_t>(out.root)].vertex;
    }
    out.timings.total_ms = ms_since(t_total);
    return out;
}

} // namespace ramus::geometry
