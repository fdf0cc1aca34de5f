#include "geometry/features/root_detection.h"

#include "geometry/error.h"
#include "geometry/features/edge_length.h"
#include "geometry/features/flat_caps.h"
#include "geometry/mesh/mesh_scale.h"
#include "geometry/mesh/simplify.h"
#include "geometry/mesh/topology.h"
#include "geometry/mesh/union_find.h"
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

void unite(std::vector<int>& parent, int a, int b) {
    a = find_root(parent, a);
    b = find_root(parent, b);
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
        !(o.curvature_radius > 0.0 && o.curvature_radius <= 20.0) || o.threads < 0 ||
        o.proxy.min_triangles < 0 || !(o.proxy.error_radii > 0.0 && o.proxy.error_radii <= 1.0)) {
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

// |area-weighted mean of H| over the vertices within `radius` of `seed` reachable from it on the
// mesh (at least its one-ring), H = (L·x)·n / (2A) the signed cotangent mean curvature (Meyer et
// al. 2003). Vertices flagged in `skip` (boundary and flat-cap vertices, whose L·x is one-sided
// or zero) and vertices whose star leaves the region are not counted. Signed values average
// noise out where |H| would accumulate it.
double averaged_mean_curvature(const Mesh& mesh, const Topology& topo,
                               const std::vector<char>& skip, int seed, double radius) {
    const Eigen::Vector3d x0 = mesh.V.row(seed).transpose();
    std::vector<int> region{seed};
    std::unordered_map<int, int> index{{seed, 0}};
    for (std::size_t q = 0; q < region.size(); ++q) {
        for (const int u : topo.one_ring(region[q])) {
            if (index.count(u) != 0) {
                continue;
            }
            if (q > 0 && (mesh.V.row(u).transpose() - x0).norm() > radius) {
                continue; // the seed's one-ring is always taken
            }
            index.emplace(u, static_cast<int>(region.size()));
            region.push_back(u);
        }
    }
    std::vector<Eigen::Vector3d> lx(region.size(), Eigen::Vector3d::Zero());
    std::vector<Eigen::Vector3d> normal(region.size(), Eigen::Vector3d::Zero());
    std::vector<double> area(region.size(), 0.0);
    std::vector<int> faces;
    for (const int v : region) {
        for (const int f : topo.vertex_faces(v)) {
            faces.push_back(f);
        }
    }
    std::sort(faces.begin(), faces.end());
    faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
    for (const int f : faces) {
        const int id[3] = {mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)};
        const Eigen::Vector3d p[3] = {mesh.V.row(id[0]).transpose(), mesh.V.row(id[1]).transpose(),
                                      mesh.V.row(id[2]).transpose()};
        const double a2 = detail::guarded_double_area(p[0], p[1], p[2]);
        if (!(a2 > 0.0)) {
            continue;
        }
        const Eigen::Vector3d fn = (p[1] - p[0]).cross(p[2] - p[0]); // area-weighted
        for (int c = 0; c < 3; ++c) {
            if (auto it = index.find(id[c]); it != index.end()) {
                normal[static_cast<std::size_t>(it->second)] += fn;
            }
        }
        for (int c = 0; c < 3; ++c) {
            // The angle at corner c weighs the opposite edge (i, j): ½·cot·(x_j − x_i).
            const int i = (c + 1) % 3;
            const int j = (c + 2) % 3;
            const double cot = (p[i] - p[c]).dot(p[j] - p[c]) / a2;
            const Eigen::Vector3d e = p[j] - p[i];
            if (auto it = index.find(id[i]); it != index.end()) {
                lx[static_cast<std::size_t>(it->second)] += 0.5 * cot * e;
            }
            if (auto it = index.find(id[j]); it != index.end()) {
                lx[static_cast<std::size_t>(it->second)] -= 0.5 * cot * e;
            }
            if (auto it = index.find(id[c]); it != index.end()) {
                area[static_cast<std::size_t>(it->second)] += a2 / 6.0;
            }
        }
    }
    double sum = 0.0;
    double weight = 0.0;
    for (std::size_t r = 0; r < region.size(); ++r) {
        // Only vertices whose whole star is inside the face set have a complete L·x.
        bool complete = true;
        for (const int f : topo.vertex_faces(region[r])) {
            complete = complete && std::binary_search(faces.begin(), faces.end(), f);
        }
        if (!complete || !(area[r] > 0.0) || skip[static_cast<std::size_t>(region[r])] != 0) {
            continue;
        }
        const double nn = normal[r].norm();
        if (!(nn > 0.0)) {
            continue;
        }
        sum += lx[r].dot(normal[r]) / (2.0 * nn); // signed H·A (sign set by the orientation)
        weight += area[r];
    }
    return weight > 0.0 ? std::abs(sum / weight) : 0.0;
}

// The length-weighted centroid of a closed vertex loop (its first vertex if degenerate).
Eigen::Vector3d loop_centroid(const Eigen::MatrixX3d& V, const std::vector<int>& loop) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    double length = 0.0;
    for (std::size_t i = 0; i < loop.size(); ++i) {
        const Eigen::Vector3d a = V.row(loop[i]).transpose();
        const Eigen::Vector3d b = V.row(loop[(i + 1) % loop.size()]).transpose();
        const double l = (b - a).norm();
        centroid += 0.5 * l * (a + b);
        length += l;
    }
    return length > 0.0 ? Eigen::Vector3d(centroid / length)
                        : Eigen::Vector3d(V.row(loop.front()).transpose());
}

// Steps 1-3 for the rounded ends (contraction, sphere test, clusters, their tips and the
// multi-scale check) on `mesh`, the input or its proxy; `on_rim_end` flags the vertices of the
// rim ends found on the input (loops, flat caps): a cluster next to them is that end. Fills the
// diagnostics of `out` for `mesh`'s vertices; returns the ends as vertices of `mesh`.
std::vector<Endpoint> rounded_ends(const Mesh& mesh, const Topology& topo,
                                   const std::vector<char>& on_rim_end, bool any_rim_end,
                                   const RootDetectionOptions& options, RootDetection& out) {
    std::vector<Endpoint> ends;
    const Eigen::Index n = mesh.V.rows();
    auto t0 = Clock::now();
    // 1. Contraction.
    const double diagonal = (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).norm();
    ContractionResult contraction = contract_mesh(mesh, options.contraction);
    out.contracted = std::move(contraction.positions);
    out.contraction_iterations = contraction.iterations;
    out.timings.contraction_ms = ms_since(t0);
    const Eigen::MatrixX3d& P = out.contracted;

    // 2. Sphere test.
    t0 = Clock::now();
    const double edge = features_detail::mean_edge_length(P, topo);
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
            if (topo.one_ring(static_cast<int>(i)).empty()) {
                continue;
            }
            Eigen::Vector3d dir;
            if (sphere_test(tree, P, P.row(i).transpose(), r2, tol, matches, &dir)) {
                out.candidates[static_cast<std::size_t>(i)] = 1;
                outward.row(i) = dir.transpose();
            }
        }
    });
    out.timings.sphere_query_ms = ms_since(t0);

    // 3. Clusters: candidate components on the mesh, joined within r in contracted space.
    const auto t_cluster = Clock::now();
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
            for (const int j : topo.one_ring(i)) {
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
        clusters[find_root(parent, i)].push_back(i);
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
        // A cluster within 2r (contracted) of a rim end's vertices is that end.
        bool at_rim_end = false;
        for (std::size_t a = 0; !at_rim_end && a < members.size(); ++a) {
            const int m = members[a];
            if (on_rim_end[static_cast<std::size_t>(m)] != 0) {
                at_rim_end = true;
                break;
            }
            if (!any_rim_end) {
                continue;
            }
            matches.clear();
            const Eigen::Vector3d p = P.row(m).transpose();
            tree.radiusSearch(p.data(), 4.0 * r2, matches, params);
            for (const auto& [j, dist2] : matches) {
                if (on_rim_end[j] != 0) {
                    at_rim_end = true;
                    break;
                }
            }
        }
        if (at_rim_end) {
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
            for (const int u : topo.one_ring(m)) {
                coherent = coherent && (P.row(u) - P.row(m)).squaredNorm() <= 100.0 * r2;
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
        ends.push_back(ep);
    }
    out.timings.clustering_ms = ms_since(t_cluster);
    return ends;
}

// Per vertex of the input, the proxy vertex nearest in edge hops (multi-source breadth-first
// search from the kept vertices): where the proxy's per-vertex diagnostics are read.
std::vector<int> nearest_kept(const Topology& topo, Eigen::Index n,
                              const std::vector<int>& to_input) {
    std::vector<int> nearest(static_cast<std::size_t>(n), -1);
    std::vector<int> queue;
    queue.reserve(static_cast<std::size_t>(n));
    for (std::size_t i = 0; i < to_input.size(); ++i) {
        nearest[static_cast<std::size_t>(to_input[i])] = static_cast<int>(i);
        queue.push_back(to_input[i]);
    }
    for (std::size_t head = 0; head < queue.size(); ++head) {
        const int v = queue[head];
        for (const int u : topo.one_ring(v)) {
            if (nearest[static_cast<std::size_t>(u)] < 0) {
                nearest[static_cast<std::size_t>(u)] = nearest[static_cast<std::size_t>(v)];
                queue.push_back(u);
            }
        }
    }
    return nearest;
}

} // namespace

RootDetection detect_root(const Mesh& mesh, const RootDetectionOptions& options) {
    validate(mesh, options);
    const auto t0 = Clock::now();
    const Topology topo(mesh.F, mesh.V.rows()); // throws InvalidInput for bad indices
    const double setup_ms = ms_since(t0);
    RootDetection out = detect_root(mesh, topo, options);
    out.timings.setup_ms += setup_ms;
    out.timings.total_ms += setup_ms;
    return out;
}

RootDetection detect_root(const Mesh& mesh, const Topology& topo,
                          const RootDetectionOptions& options) {
    validate(mesh, options);
    if (topo.vertex_count() != mesh.V.rows() || topo.face_count() != mesh.F.rows()) {
        throw InvalidInput("detect_root: the topology belongs to another mesh");
    }
    const auto t_total = Clock::now();
    RootDetection out;
    const Eigen::Index n = mesh.V.rows();
    auto t0 = Clock::now();
    const std::vector<std::vector<int>>& loops = topo.boundary_loops();
    out.timings.setup_ms = ms_since(t0);

    // Rim ends, on the input: boundary loops and flat caps (clipped vessel ends, open or closed
    // by a planar disc). Their vertices are flagged; sphere-test clusters next to them are that
    // end.
    t0 = Clock::now();
    const std::vector<FlatCap> caps = find_flat_caps(mesh, topo, options.flat_caps);
    std::vector<char> on_rim_end(static_cast<std::size_t>(n), 0);
    for (const auto& loop : loops) {
        for (const int v : loop) {
            on_rim_end[static_cast<std::size_t>(v)] = 1;
        }
    }
    for (const FlatCap& cap : caps) {
        for (const int v : cap.vertices) {
            on_rim_end[static_cast<std::size_t>(v)] = 1;
        }
    }
    const bool any_rim_end = !loops.empty() || !caps.empty();
    const double rim_ms = ms_since(t0);

    const RootProxyOptions& proxy = options.proxy;
    if (proxy.min_triangles > 0 && mesh.F.rows() >= proxy.min_triangles) {
        // The rounded ends on a simplified proxy whose vertices are input vertices: the
        // contraction's cost grows faster than the mesh, and it needs the vessels' shape only.
        t0 = Clock::now();
        const SimplifiedMesh s =
            simplify_mesh(mesh, proxy.error_radii * measure_mesh(mesh.V, mesh.F, topo).radius);
        const Topology proxy_topo(s.mesh.F, s.mesh.V.rows());
        std::vector<char> proxy_rim(s.to_input.size(), 0);
        for (std::size_t i = 0; i < s.to_input.size(); ++i) {
            proxy_rim[i] = on_rim_end[static_cast<std::size_t>(s.to_input[i])];
        }
        out.proxy_triangles = static_cast<long>(s.mesh.F.rows());
        out.proxy_error = s.error;
        out.timings.proxy_ms = ms_since(t0);
        RootDetection on_proxy;
        out.endpoints = rounded_ends(s.mesh, proxy_topo, proxy_rim, any_rim_end, options, on_proxy);
        for (Endpoint& ep : out.endpoints) {
            ep.vertex = s.to_input[static_cast<std::size_t>(ep.vertex)];
            ep.position = mesh.V.row(ep.vertex).transpose();
        }
        out.timings.contraction_ms = on_proxy.timings.contraction_ms;
        out.timings.sphere_query_ms = on_proxy.timings.sphere_query_ms;
        out.timings.clustering_ms = on_proxy.timings.clustering_ms;
        out.contraction_iterations = on_proxy.contraction_iterations;
        out.sphere_radius = on_proxy.sphere_radius;
        const std::vector<int> nearest = nearest_kept(topo, n, s.to_input);
        out.contracted.resize(n, 3);
        out.candidates.assign(static_cast<std::size_t>(n), 0);
        for (Eigen::Index v = 0; v < n; ++v) {
            const int k = nearest[static_cast<std::size_t>(v)];
            if (k >= 0) {
                out.contracted.row(v) = on_proxy.contracted.row(k);
                out.candidates[static_cast<std::size_t>(v)] =
                    on_proxy.candidates[static_cast<std::size_t>(k)];
            } else {
                out.contracted.row(v) = mesh.V.row(v); // no kept triangle reaches it
            }
        }
    } else {
        out.endpoints = rounded_ends(mesh, topo, on_rim_end, any_rim_end, options, out);
    }
    const auto t_cluster = Clock::now();
    for (const auto& loop : loops) {
        const Eigen::Vector3d centroid = loop_centroid(mesh.V, loop);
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
        ep.vertices.assign(loop.begin(), loop.end());
        out.endpoints.push_back(ep);
    }
    for (const FlatCap& cap : caps) {
        Endpoint ep;
        ep.kind = EndpointKind::flat_cap;
        double nearest = std::numeric_limits<double>::infinity();
        for (const int v : cap.vertices) {
            const double dv = (mesh.V.row(v).transpose() - cap.centroid).norm();
            if (dv < nearest) {
                nearest = dv;
                ep.vertex = v;
            }
        }
        ep.radius = cap.radius;
        ep.position = mesh.V.row(ep.vertex).transpose();
        ep.support = static_cast<int>(cap.rim.size());
        ep.vertices = cap.vertices;
        out.endpoints.push_back(ep);
    }
    out.flat_caps = static_cast<int>(caps.size());
    out.timings.clustering_ms += rim_ms + ms_since(t_cluster);
    out.timings.sphere_test_ms = out.timings.sphere_query_ms + out.timings.clustering_ms;

    // 4. Root: the end of least absolute mean curvature. Rim ends (loops, flat caps) bound a
    //    tube of their rim radius R, whose mean curvature is 1/(2R); a rounded (sphere-test) end
    //    is measured on the surface, averaged over its cap and the wall next to it.
    t0 = Clock::now();
    const double original_edge = features_detail::mean_edge_length(mesh.V, topo);
    for (Endpoint& ep : out.endpoints) {
        if (ep.kind == EndpointKind::cap) {
            const double radius =
                std::max(options.curvature_radius * ep.radius, 2.0 * original_edge);
            ep.mean_curvature = averaged_mean_curvature(mesh, topo, on_rim_end, ep.vertex, radius);
        } else {
            ep.mean_curvature =
                ep.radius > 0.0 ? 0.5 / ep.radius : std::numeric_limits<double>::infinity();
        }
    }
    out.timings.curvature_ms = ms_since(t0);
    t0 = Clock::now();
    for (std::size_t e = 0; e < out.endpoints.size(); ++e) {
        if (out.root < 0 || out.endpoints[e].mean_curvature <
                                out.endpoints[static_cast<std::size_t>(out.root)].mean_curvature) {
            out.root = static_cast<int>(e);
        }
    }
    if (out.root >= 0) {
        out.root_vertex = out.endpoints[static_cast<std::size_t>(out.root)].vertex;
    }
    out.timings.clustering_ms += ms_since(t0);
    out.timings.sphere_test_ms = out.timings.sphere_query_ms + out.timings.clustering_ms;
    out.timings.total_ms = ms_since(t_total);
    return out;
}

} // namespace ramus::geometry
