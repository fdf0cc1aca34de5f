#include "geometry/features/vessel_tree.h"

#include "geometry/curvature/curvature.h"
#include "geometry/error.h"
#include "geometry/features/edge_length.h"
#include "geometry/mesh/topology.h"
#include "geometry/mesh/union_find.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <optional>
#include <string>

namespace ramus::geometry {

const char* to_string(VesselNodeKind kind) {
    switch (kind) {
    case VesselNodeKind::root:
        return "root";
    case VesselNodeKind::junction:
        return "junction";
    case VesselNodeKind::end:
        return "end";
    }
    return "end";
}

std::vector<RadiusPolyline> centerline_polylines(const VesselTree& tree) {
    std::vector<RadiusPolyline> lines;
    lines.reserve(tree.branches.size());
    for (std::size_t b = 0; b < tree.branches.size(); ++b) {
        const VesselBranch& br = tree.branches[b];
        lines.push_back({br.centerline, br.centerline_radius, static_cast<int>(b)});
    }
    return lines;
}

int VesselTree::count(VesselNodeKind kind) const {
    return static_cast<int>(std::count_if(nodes.begin(), nodes.end(),
                                          [&](const VesselNode& n) { return n.kind == kind; }));
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double median_of(std::vector<double> values) {
    if (values.empty()) {
        return kNaN;
    }
    const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), mid, values.end());
    return *mid;
}

// The join tree of U before it becomes a VesselTree: nodes, arcs (branches) and each vertex's
// arc, with absorbed arcs aliased to the arc that took them in.
struct Sweep {
    struct Node {
        VesselNodeKind kind;
        int vertex;
        bool alive = true;
    };
    struct Arc {
        int top = -1, bottom = -1; // node ids: top = higher U (away from the root)
    };
    std::vector<Node> nodes;
    std::vector<Arc> arcs;
    std::vector<int> arc_alias; // union-find over arcs
    std::vector<int> vertex_arc;

    int new_node(VesselNodeKind kind, int vertex) {
        nodes.push_back({kind, vertex, true});
        return static_cast<int>(nodes.size()) - 1;
    }
    int new_arc(int top) {
        arcs.push_back({top, -1});
        arc_alias.push_back(static_cast<int>(arcs.size()) - 1);
        return static_cast<int>(arcs.size()) - 1;
    }
    int arc_of(int a) { return find_root(arc_alias, a); }
};

} // namespace

VesselTree extract_vessel_tree(const Mesh& mesh, const Eigen::VectorXd& U,
                               const std::vector<int>& roots, const std::vector<int>& source_set,
                               const Eigen::VectorXd& principal_curvature,
                               const VesselTreeOptions& options) {
    const Topology topo(mesh.F, mesh.V.rows()); // throws InvalidInput for bad indices
    return extract_vessel_tree(mesh, topo, U, roots, source_set, principal_curvature, options);
}

VesselTree extract_vessel_tree(const Mesh& mesh, const Topology& topo, const Eigen::VectorXd& U,
                               const std::vector<int>& roots, const std::vector<int>& source_set,
                               const Eigen::VectorXd& principal_curvature,
                               const VesselTreeOptions& options) {
    const Eigen::Index n = mesh.V.rows();
    if (topo.vertex_count() != n || topo.face_count() != mesh.F.rows()) {
        throw InvalidInput("vessel tree: the topology is not the mesh's");
    }
    if (n == 0 || mesh.F.rows() == 0) {
        throw InvalidInput("vessel tree: the mesh is empty");
    }
    if (U.size() != n || principal_curvature.size() != n) {
        throw InvalidInput("vessel tree: U and the curvature need one value per vertex (" +
                           std::to_string(n) + ")");
    }
    if (!(options.persistence_radii >= 0.0) || !(options.slice_radii > 0.0) ||
        !(options.junction_margin_radii >= 0.0)) {
        throw InvalidInput("vessel tree: invalid options");
    }
    for (const int v : roots) {
        if (v < 0 || v >= n) {
            throw InvalidInput("vessel tree: root vertex " + std::to_string(v) + " out of range");
        }
    }
    for (const int v : source_set) {
        if (v < 0 || v >= n) {
            throw InvalidInput("vessel tree: source vertex " + std::to_string(v) + " out of range");
        }
    }
    const double edge = features_detail::mean_edge_length(mesh.V, topo);
    const double diagonal = (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).norm();
    // Vessel radius per vertex, 1/κ (NaN where planar: a flat cap's disc says nothing).
    const double kappa_floor = kPlanarCurvature / std::max(diagonal, 1e-300);
    std::vector<double> radius(static_cast<std::size_t>(n), kNaN);
    for (Eigen::Index v = 0; v < n; ++v) {
        const double k = principal_curvature[v];
        if (std::isfinite(k) && k > kappa_floor) {
            radius[static_cast<std::size_t>(v)] = 1.0 / k;
        }
    }
    auto higher = [&](int a, int b) { // a above b in the sweep order
        return U[a] > U[b] || (U[a] == U[b] && a > b);
    };

    // Boundary loops (clipped ends) and the one through the source.
    std::vector<int> loop_of(static_cast<std::size_t>(n), -1);
    for (std::size_t l = 0; l < topo.boundary_loops().size(); ++l) {
        for (const int v : topo.boundary_loops()[l]) {
            loop_of[static_cast<std::size_t>(v)] = static_cast<int>(l);
        }
    }
    int source_loop = -1;
    for (const int v : roots) {
        source_loop = loop_of[static_cast<std::size_t>(v)] >= 0
                          ? loop_of[static_cast<std::size_t>(v)]
                          : source_loop;
    }
    // --- The sweep from the maxima down (header). ---
    std::vector<int> order;
    order.reserve(static_cast<std::size_t>(n));
    for (Eigen::Index v = 0; v < n; ++v) {
        if (std::isfinite(U[v])) {
            order.push_back(static_cast<int>(v));
        }
    }
    std::sort(order.begin(), order.end(), higher);
    struct Component {
        int maximum = -1, arc = -1;
        double radius_sum = 0.0;
        int radius_count = 0;
    };
    std::vector<int> parent(static_cast<std::size_t>(n), -1);
    std::vector<Component> comp(static_cast<std::size_t>(n)); // valid at union-find roots
    Sweep sweep;
    sweep.vertex_arc.assign(static_cast<std::size_t>(n), -1);
    std::vector<int> touching;
    std::vector<double> ring_radii;
    for (const int v : order) {
        touching.clear();
        for (const int w : topo.one_ring(v)) {
            if (parent[static_cast<std::size_t>(w)] >= 0) {
                touching.push_back(find_root(parent, w));
            }
        }
        std::sort(touching.begin(), touching.end());
        touching.erase(std::unique(touching.begin(), touching.end()), touching.end());
        const double rv = radius[static_cast<std::size_t>(v)];
        if (touching.empty()) {
            // A maximum: a new component and a candidate end.
            parent[static_cast<std::size_t>(v)] = v;
            Component& c = comp[static_cast<std::size_t>(v)];
            c.maximum = v;
            c.arc = sweep.new_arc(sweep.new_node(VesselNodeKind::end, v));
            if (std::isfinite(rv)) {
                c.radius_sum = rv;
                c.radius_count = 1;
            }
            sweep.vertex_arc[static_cast<std::size_t>(v)] = c.arc;
            continue;
        }
        // Elder first: the component with the highest maximum lives on.
        std::sort(touching.begin(), touching.end(), [&](int a, int b) {
            return higher(comp[static_cast<std::size_t>(a)].maximum,
                          comp[static_cast<std::size_t>(b)].maximum);
        });
        const int elder = touching.front();
        if (touching.size() > 1) {
            // The vessel radius at the merge: the median over the vertex and its one-ring.
            ring_radii.clear();
            if (std::isfinite(rv)) {
                ring_radii.push_back(rv);
            }
            for (const int w : topo.one_ring(v)) {
                if (std::isfinite(radius[static_cast<std::size_t>(w)])) {
                    ring_radii.push_back(radius[static_cast<std::size_t>(w)]);
                }
            }
            const double r_here = median_of(ring_radii);
            bool junction = false;
            std::vector<int> young_branches;
            for (std::size_t i = 1; i < touching.size(); ++i) {
                const Component& y = comp[static_cast<std::size_t>(touching[i])];
                const double r_young = y.radius_count > 0 ? y.radius_sum / y.radius_count : kNaN;
                double r = std::max(std::isfinite(r_here) ? r_here : 0.0,
                                    std::isfinite(r_young) ? r_young : 0.0);
                if (!(r > 0.0)) {
                    r = 4.0 * edge;
                }
                const double persistence = U[y.maximum] - U[v];
                // A component that already carries a junction is a subtree: never absorbed.
                const int arc = sweep.arc_of(y.arc);
                const bool subtree = sweep
                                         .nodes[static_cast<std::size_t>(
                                             sweep.arcs[static_cast<std::size_t>(arc)].top)]
                                         .kind == VesselNodeKind::junction;
                // A clipped end of its own (the young maximum on a boundary loop none of whose
                // vertices the elder holds) is a vessel however short the stub left by the clip.
                bool own_rim = false;
                const int loop = loop_of[static_cast<std::size_t>(y.maximum)];
                if (loop >= 0 && loop != source_loop) {
                    own_rim = true;
                    for (const int w : topo.boundary_loops()[static_cast<std::size_t>(loop)]) {
                        if (parent[static_cast<std::size_t>(w)] >= 0 &&
                            find_root(parent, w) == elder) {
                            own_rim = false;
                            break;
                        }
                    }
                }
                if (persistence >= options.persistence_radii * r || subtree || own_rim) {
                    young_branches.push_back(arc);
                    junction = true;
                } else {
                    // Noise: the young branch (and its end) become part of the elder's.
                    sweep
                        .nodes[static_cast<std::size_t>(
                            sweep.arcs[static_cast<std::size_t>(arc)].top)]
                        .alive = false;
                    sweep.arc_alias[static_cast<std::size_t>(arc)] =
                        sweep.arc_of(comp[static_cast<std::size_t>(elder)].arc);
                }
            }
            Component merged = comp[static_cast<std::size_t>(elder)];
            for (std::size_t i = 1; i < touching.size(); ++i) {
                const Component& y = comp[static_cast<std::size_t>(touching[i])];
                merged.radius_sum += y.radius_sum;
                merged.radius_count += y.radius_count;
                parent[static_cast<std::size_t>(touching[i])] = elder;
            }
            if (junction) {
                const int node = sweep.new_node(VesselNodeKind::junction, v);
                sweep.arcs[static_cast<std::size_t>(sweep.arc_of(merged.arc))].bottom = node;
                for (const int arc : young_branches) {
                    sweep.arcs[static_cast<std::size_t>(arc)].bottom = node;
                }
                merged.arc = sweep.new_arc(node);
            }
            comp[static_cast<std::size_t>(elder)] = merged;
        }
        parent[static_cast<std::size_t>(v)] = elder;
        Component& c = comp[static_cast<std::size_t>(elder)];
        if (std::isfinite(rv)) {
            c.radius_sum += rv;
            c.radius_count += 1;
        }
        sweep.vertex_arc[static_cast<std::size_t>(v)] = sweep.arc_of(c.arc);
    }
    // Each component left ends at its root: the given root in it, else its lowest vertex.
    std::vector<int> root_of_comp(static_cast<std::size_t>(n), -1);
    for (const int r : roots) {
        if (parent[static_cast<std::size_t>(r)] >= 0) {
            root_of_comp[static_cast<std::size_t>(find_root(parent, r))] = r;
        }
    }
    for (auto it = order.rbegin(); it != order.rend(); ++it) {
        const int c = find_root(parent, *it);
        if (root_of_comp[static_cast<std::size_t>(c)] == -1) {
            root_of_comp[static_cast<std::size_t>(c)] = *it;
        }
        if (root_of_comp[static_cast<std::size_t>(c)] >= 0) {
            const int node =
                sweep.new_node(VesselNodeKind::root, root_of_comp[static_cast<std::size_t>(c)]);
            sweep
                .arcs[static_cast<std::size_t>(sweep.arc_of(comp[static_cast<std::size_t>(c)].arc))]
                .bottom = node;
            root_of_comp[static_cast<std::size_t>(c)] = -2; // done
        }
    }

    // --- Branch and node ids in breadth-first order from the roots. ---
    VesselTree tree;
    std::vector<int> node_id(sweep.nodes.size(), -1), arc_id(sweep.arcs.size(), -1);
    std::vector<std::vector<int>> arcs_from(sweep.nodes.size());
    for (std::size_t a = 0; a < sweep.arcs.size(); ++a) {
        // (Every live arc ends somewhere: at a junction or a root; the check keeps a broken
        // invariant from indexing out of range.)
        if (sweep.arc_of(static_cast<int>(a)) == static_cast<int>(a) && sweep.arcs[a].bottom >= 0) {
            arcs_from[static_cast<std::size_t>(sweep.arcs[a].bottom)].push_back(
                static_cast<int>(a));
        }
    }
    std::vector<int> queue;
    for (std::size_t k = 0; k < sweep.nodes.size(); ++k) {
        if (sweep.nodes[k].kind == VesselNodeKind::root) {
            node_id[k] = static_cast<int>(tree.nodes.size());
            tree.nodes.push_back({VesselNodeKind::root, sweep.nodes[k].vertex, {}});
            queue.push_back(static_cast<int>(k));
        }
    }
    std::vector<int> branch_arc; // branch id -> sweep arc
    for (std::size_t q = 0; q < queue.size(); ++q) {
        const int from = queue[q];
        for (const int a : arcs_from[static_cast<std::size_t>(from)]) {
            const int top = sweep.arcs[static_cast<std::size_t>(a)].top;
            node_id[static_cast<std::size_t>(top)] = static_cast<int>(tree.nodes.size());
            tree.nodes.push_back({sweep.nodes[static_cast<std::size_t>(top)].kind,
                                  sweep.nodes[static_cast<std::size_t>(top)].vertex,
                                  {}});
            arc_id[static_cast<std::size_t>(a)] = static_cast<int>(tree.branches.size());
            VesselBranch b;
            b.from = node_id[static_cast<std::size_t>(from)];
            b.to = node_id[static_cast<std::size_t>(top)];
            tree.branches.push_back(std::move(b));
            branch_arc.push_back(a);
            queue.push_back(top);
        }
    }
    const int branch_count = static_cast<int>(tree.branches.size());
    tree.branch = Eigen::VectorXi::Constant(n, -1);
    for (Eigen::Index v = 0; v < n; ++v) {
        const int a = sweep.vertex_arc[static_cast<std::size_t>(v)];
        if (a >= 0) {
            tree.branch[v] = arc_id[static_cast<std::size_t>(sweep.arc_of(a))];
        }
    }

    // --- Patches in one piece: smaller pieces go to the neighbouring branch they touch most. ---
    for (int round = 0; round < 4; ++round) {
        std::vector<int> piece(static_cast<std::size_t>(n), -1), piece_size, piece_branch;
        std::vector<int> stack;
        for (Eigen::Index s = 0; s < n; ++s) {
            if (tree.branch[s] < 0 || piece[static_cast<std::size_t>(s)] >= 0) {
                continue;
            }
            const int id = static_cast<int>(piece_size.size());
            piece_size.push_back(0);
            piece_branch.push_back(tree.branch[s]);
            stack.assign(1, static_cast<int>(s));
            piece[static_cast<std::size_t>(s)] = id;
            while (!stack.empty()) {
                const int v = stack.back();
                stack.pop_back();
                ++piece_size.back();
                for (const int w : topo.one_ring(v)) {
                    if (piece[static_cast<std::size_t>(w)] < 0 &&
                        tree.branch[w] == tree.branch[v]) {
                        piece[static_cast<std::size_t>(w)] = id;
                        stack.push_back(w);
                    }
                }
            }
        }
        std::vector<int> largest(static_cast<std::size_t>(branch_count), -1);
        for (std::size_t p = 0; p < piece_size.size(); ++p) {
            int& best = largest[static_cast<std::size_t>(piece_branch[p])];
            if (best < 0 || piece_size[p] > piece_size[static_cast<std::size_t>(best)]) {
                best = static_cast<int>(p);
            }
        }
        // Per stray piece, the branch across most of its edges out.
        std::vector<std::vector<std::pair<int, int>>> contacts(piece_size.size());
        bool changed = false;
        for (Eigen::Index v = 0; v < n; ++v) {
            const int p = piece[static_cast<std::size_t>(v)];
            if (p < 0 ||
                largest[static_cast<std::size_t>(piece_branch[static_cast<std::size_t>(p)])] == p) {
                continue;
            }
            for (const int w : topo.one_ring(static_cast<int>(v))) {
                const int b = tree.branch[w];
                if (b >= 0 && b != tree.branch[v]) {
                    auto& list = contacts[static_cast<std::size_t>(p)];
                    auto it = std::find_if(list.begin(), list.end(),
                                           [&](const auto& e) { return e.first == b; });
                    if (it == list.end()) {
                        list.emplace_back(b, 1);
                    } else {
                        ++it->second;
                    }
                }
            }
        }
        std::vector<int> target(piece_size.size(), -1);
        for (std::size_t p = 0; p < piece_size.size(); ++p) {
            const auto& list = contacts[p];
            if (!list.empty()) {
                target[p] =
                    std::max_element(list.begin(), list.end(), [](const auto& a, const auto& b) {
                        return a.second < b.second;
                    })->first;
            }
        }
        for (Eigen::Index v = 0; v < n; ++v) {
            const int p = piece[static_cast<std::size_t>(v)];
            if (p >= 0 && target[static_cast<std::size_t>(p)] >= 0) {
                tree.branch[v] = target[static_cast<std::size_t>(p)];
                changed = true;
            }
        }
        if (!changed) {
            break;
        }
    }

    // --- Centre lines (header): slices by U per branch. ---
    std::vector<std::vector<int>> members(static_cast<std::size_t>(branch_count));
    for (Eigen::Index v = 0; v < n; ++v) {
        if (tree.branch[v] >= 0) {
            members[static_cast<std::size_t>(tree.branch[v])].push_back(static_cast<int>(v));
        }
    }
    std::vector<std::vector<int>> faces_of(static_cast<std::size_t>(branch_count));
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
        const int b = tree.branch[mesh.F(f, 0)];
        if (b >= 0 && tree.branch[mesh.F(f, 1)] == b && tree.branch[mesh.F(f, 2)] == b) {
            faces_of[static_cast<std::size_t>(b)].push_back(static_cast<int>(f));
        }
    }
    struct Slices {
        double u_low = 0.0, u_high = 0.0, thickness = 1.0, median_radius = 0.0;
        std::vector<Eigen::Vector3d> centroid;
        std::vector<double> radius, u_centre;
    };
    std::vector<Slices> slices(static_cast<std::size_t>(branch_count));
    for (int b = 0; b < branch_count; ++b) {
        VesselBranch& br = tree.branches[static_cast<std::size_t>(b)];
        Slices& s = slices[static_cast<std::size_t>(b)];
        const std::vector<int>& vs = members[static_cast<std::size_t>(b)];
        br.vertex_count = static_cast<int>(vs.size());
        s.u_low = U[tree.nodes[static_cast<std::size_t>(br.from)].vertex];
        s.u_high = U[tree.nodes[static_cast<std::size_t>(br.to)].vertex];
        std::vector<double> rs;
        for (const int v : vs) {
            if (std::isfinite(radius[static_cast<std::size_t>(v)])) {
                rs.push_back(radius[static_cast<std::size_t>(v)]);
            }
        }
        s.median_radius = rs.empty() ? 4.0 * edge : median_of(rs);
        const double span = std::max(s.u_high - s.u_low, 0.0);
        const int count = std::max(
            1, static_cast<int>(std::ceil(span / (options.slice_radii * s.median_radius))));
        s.thickness = span > 0.0 ? span / count : 1.0;
        // Each slice's cross-section: the level set of U at the slice's centre on the branch's
        // faces, a closed curve around the vessel; its length-weighted centroid is the centre-line
        // point and the curve's mean distance to it the radius (independent of how the vertices
        // fall into slices). Where the curve misses a slice (a thin end), its vertices' mean.
        const auto count_u = static_cast<std::size_t>(count);
        std::vector<Eigen::Vector3d> curve_sum(count_u, Eigen::Vector3d::Zero()),
            vertex_sum(count_u, Eigen::Vector3d::Zero());
        std::vector<double> curve_length(count_u, 0.0);
        std::vector<int> members_in(count_u, 0), rim_crossings(count_u, 0);
        struct Segment {
            Eigen::Vector3d mid;
            double length;
            std::size_t slice;
        };
        std::vector<Segment> segments;
        for (const int f : faces_of[static_cast<std::size_t>(b)]) {
            const int a[3] = {mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)};
            const double u[3] = {U[a[0]], U[a[1]], U[a[2]]};
            const double lo = std::min({u[0], u[1], u[2]}), hi = std::max({u[0], u[1], u[2]});
            if (!(span > 0.0) || !(hi > lo)) {
                continue;
            }
            const int k0 =
                std::max(0, static_cast<int>(std::ceil((lo - s.u_low) / s.thickness - 0.5)));
            const int k1 = std::min(
                count - 1, static_cast<int>(std::floor((hi - s.u_low) / s.thickness - 0.5)));
            for (int k = k0; k <= k1; ++k) {
                const double c = s.u_low + (k + 0.5) * s.thickness;
                if (!(lo < c && c < hi)) {
                    continue;
                }
                Eigen::Vector3d p[2];
                int found = 0;
                for (int e = 0; e < 3 && found < 2; ++e) {
                    const int i0 = e, i1 = (e + 1) % 3;
                    if ((u[i0] < c) != (u[i1] < c)) {
                        const int edge_id = topo.face_edges()(f, e);
                        if (edge_id >= 0 && topo.is_boundary_edge(edge_id)) {
                            ++rim_crossings[static_cast<std::size_t>(k)];
                        }
                        const double t = (c - u[i0]) / (u[i1] - u[i0]);
                        p[found++] = mesh.V.row(a[i0]).transpose() +
                                     t * (mesh.V.row(a[i1]) - mesh.V.row(a[i0])).transpose();
                    }
                }
                if (found == 2) {
                    const double len = (p[1] - p[0]).norm();
                    const Eigen::Vector3d mid = 0.5 * (p[0] + p[1]);
                    curve_sum[static_cast<std::size_t>(k)] += len * mid;
                    curve_length[static_cast<std::size_t>(k)] += len;
                    segments.push_back({mid, len, static_cast<std::size_t>(k)});
                }
            }
        }
        auto slice_of = [&](int v) {
            const int k =
                span > 0.0 ? static_cast<int>(std::floor((U[v] - s.u_low) / s.thickness)) : 0;
            return static_cast<std::size_t>(std::clamp(k, 0, count - 1));
        };
        for (const int v : vs) {
            vertex_sum[slice_of(v)] += mesh.V.row(v).transpose();
            ++members_in[slice_of(v)];
        }
        std::vector<Eigen::Vector3d> centre(count_u);
        std::vector<char> by_curve(count_u, 0);
        for (std::size_t k = 0; k < count_u; ++k) {
            if (curve_length[k] > 0.0) {
                centre[k] = curve_sum[k] / curve_length[k];
                by_curve[k] = 1;
            } else if (members_in[k] > 0) {
                centre[k] = vertex_sum[k] / members_in[k];
            }
        }
        std::vector<double> dist(count_u, 0.0);
        for (const Segment& seg : segments) {
            dist[seg.slice] += seg.length * (seg.mid - centre[seg.slice]).norm();
        }
        for (const int v : vs) {
            const std::size_t k = slice_of(v);
            if (!by_curve[k]) {
                dist[k] += (mesh.V.row(v).transpose() - centre[k]).norm();
            }
        }
        // A level set that runs into an open rim (near a clipped end whose rim is no level set
        // of U) is an arc, not a cross-section: left out while closed ones remain.
        const bool any_closed = [&] {
            for (std::size_t k = 0; k < count_u; ++k) {
                if (by_curve[k] && rim_crossings[k] == 0) {
                    return true;
                }
            }
            return false;
        }();
        for (std::size_t k = 0; k < count_u; ++k) {
            if ((!by_curve[k] && members_in[k] == 0) || (any_closed && rim_crossings[k] > 0)) {
                continue;
            }
            s.centroid.push_back(centre[k]);
            s.radius.push_back(by_curve[k] ? dist[k] / curve_length[k] : dist[k] / members_in[k]);
            s.u_centre.push_back(s.u_low + (static_cast<double>(k) + 0.5) * s.thickness);
        }
    }
    // Node positions. Roots: the source set's centroid (when the root is in it), else the root
    // vertex; ends: the centroid of the boundary loop their maximum is on (a clipped end), else
    // the maximum (a tip's apex, a flat cap's centre); junctions: the point nearest to the axes of
    // the branches meeting there (each a line fitted to its centre-line points 1–4 radii away):
    // the crotch, where the level sets split, lies up to ~2 radii past the true branching point.
    Eigen::Vector3d source_centroid = Eigen::Vector3d::Zero();
    for (const int v : source_set) {
        source_centroid += mesh.V.row(v).transpose();
    }
    if (!source_set.empty()) {
        source_centroid /= static_cast<double>(source_set.size());
    }
    std::vector<Eigen::Vector3d> loop_centroid;
    for (const auto& loop : topo.boundary_loops()) {
        Eigen::Vector3d c = Eigen::Vector3d::Zero();
        for (const int v : loop) {
            c += mesh.V.row(v).transpose();
        }
        loop_centroid.push_back(c / static_cast<double>(loop.size()));
    }
    for (VesselNode& node : tree.nodes) {
        node.position = mesh.V.row(node.vertex).transpose();
        if (node.kind == VesselNodeKind::root &&
            std::find(source_set.begin(), source_set.end(), node.vertex) != source_set.end()) {
            node.position = source_centroid;
        } else if (loop_of[static_cast<std::size_t>(node.vertex)] >= 0) {
            // A clipped end (an end, or a root given as one vertex of its rim): the rim's centre.
            node.position = loop_centroid[static_cast<std::size_t>(
                loop_of[static_cast<std::size_t>(node.vertex)])];
        }
    }
    std::vector<std::vector<int>> incident(tree.nodes.size());
    for (int b = 0; b < branch_count; ++b) {
        incident[static_cast<std::size_t>(tree.branches[static_cast<std::size_t>(b)].from)]
            .push_back(b);
        incident[static_cast<std::size_t>(tree.branches[static_cast<std::size_t>(b)].to)].push_back(
            b);
    }
    // A root on a curved source set (a rounded end taken as a cap): its centroid lies inside the
    // vessel; the centre line starts where the set reaches farthest along the axis (on a flat cap
    // or a rim that is the centroid itself).
    for (std::size_t k = 0; k < tree.nodes.size(); ++k) {
        VesselNode& node = tree.nodes[k];
        if (node.kind != VesselNodeKind::root || incident[k].empty() ||
            std::find(source_set.begin(), source_set.end(), node.vertex) == source_set.end()) {
            continue;
        }
        const Slices& sl = slices[static_cast<std::size_t>(incident[k].front())];
        if (sl.centroid.empty() || (node.position - sl.centroid.front()).norm() == 0.0) {
            continue;
        }
        const Eigen::Vector3d axis = (node.position - sl.centroid.front()).normalized();
        double reach = 0.0;
        for (const int v : source_set) {
            reach = std::max(reach, (mesh.V.row(v).transpose() - node.position).dot(axis));
        }
        node.position += reach * axis;
    }
    // A junction's size: the widest vessel meeting there (the parent, as a rule).
    std::vector<double> node_radius(tree.nodes.size(), 0.0);
    for (std::size_t k = 0; k < tree.nodes.size(); ++k) {
        for (const int b : incident[k]) {
            node_radius[k] =
                std::max(node_radius[k], slices[static_cast<std::size_t>(b)].median_radius);
        }
    }
    struct Axis {
        Eigen::Vector3d point, direction;
    };
    // Per junction, the axis of the branch below it, pointing into the junction (zero if none).
    std::vector<Eigen::Vector3d> into_junction(tree.nodes.size(), Eigen::Vector3d::Zero());
    for (std::size_t k = 0; k < tree.nodes.size(); ++k) {
        VesselNode& node = tree.nodes[k];
        if (node.kind != VesselNodeKind::junction) {
            continue;
        }
        const double R = node_radius[k];
        // First guess: the top centre-line point of the branch below.
        int below = -1;
        for (const int b : incident[k]) {
            if (tree.branches[static_cast<std::size_t>(b)].to == static_cast<int>(k)) {
                below = b;
                if (!slices[static_cast<std::size_t>(b)].centroid.empty()) {
                    node.position = slices[static_cast<std::size_t>(b)].centroid.back();
                }
            }
        }
        // Each branch's axis near the junction: a line through its centre-line points from R to
        // R + 3 of its own radii away (outside the parent's tube, where the cross-sections are
        // the branch's own).
        auto fit_axis = [&](int b) -> std::optional<Axis> {
            const Slices& sl = slices[static_cast<std::size_t>(b)];
            const double reach = R + 3.0 * sl.median_radius;
            std::vector<Eigen::Vector3d> near;
            for (const Eigen::Vector3d& c : sl.centroid) {
                const double d = (c - node.position).norm();
                if (d >= R && d <= reach) {
                    near.push_back(c);
                }
            }
            if (near.size() < 2) {
                return std::nullopt;
            }
            Eigen::Vector3d mean = Eigen::Vector3d::Zero();
            for (const auto& c : near) {
                mean += c;
            }
            mean /= static_cast<double>(near.size());
            Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
            for (const auto& c : near) {
                cov += (c - mean) * (c - mean).transpose();
            }
            const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
            return Axis{mean, eig.eigenvectors().col(2)};
        };
        std::optional<Axis> parent_axis;
        std::vector<Axis> child_axes;
        for (const int b : incident[k]) {
            if (const std::optional<Axis> axis = fit_axis(b)) {
                if (b == below) {
                    parent_axis = axis;
                } else {
                    child_axes.push_back(*axis);
                }
            }
        }
        // The branching point: nearest to the axes of all branches meeting there (children of a
        // bowed parent start along their own axes, so the parent's axis alone would misplace it).
        if (parent_axis) {
            into_junction[k] = parent_axis->direction;
            if (into_junction[k].dot(node.position - parent_axis->point) < 0.0) {
                into_junction[k] = -into_junction[k];
            }
            child_axes.push_back(*parent_axis);
        }
        if (child_axes.size() >= 2) {
            Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
            Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
            for (const Axis& c : child_axes) {
                const Eigen::Matrix3d P =
                    Eigen::Matrix3d::Identity() - c.direction * c.direction.transpose();
                A += P;
                rhs += P * c.point;
            }
            // Nearly parallel axes (a straight continuation) leave the point along them open.
            const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> check(A);
            if (check.eigenvalues().minCoeff() > 0.05 * static_cast<double>(child_axes.size())) {
                node.position = A.ldlt().solve(rhs);
            }
        }
    }
    tree.branch_u = Eigen::VectorXd::Constant(n, kNaN);
    for (int b = 0; b < branch_count; ++b) {
        VesselBranch& br = tree.branches[static_cast<std::size_t>(b)];
        const Slices& s = slices[static_cast<std::size_t>(b)];
        const VesselNode& from = tree.nodes[static_cast<std::size_t>(br.from)];
        const VesselNode& to = tree.nodes[static_cast<std::size_t>(br.to)];
        // Centre-line points within a radius of a junction are cross-sections of two vessels:
        // the polyline goes straight to the junction instead.
        // (A junction's reach is the widest vessel there: a thin child's first radius or two
        // inside a wide parent are the parent's cross-sections.)
        const double trim_from =
            options.junction_margin_radii * node_radius[static_cast<std::size_t>(br.from)];
        const double trim_to =
            options.junction_margin_radii * node_radius[static_cast<std::size_t>(br.to)];
        // A root that is one vertex (a user's, a rounded end's): U's first level sets are rings
        // around that vertex, not cross-sections, for about two radii.
        const bool vertex_root =
            from.kind == VesselNodeKind::root &&
            std::find(source_set.begin(), source_set.end(), from.vertex) == source_set.end();
        const double trim_root = 2.0 * options.junction_margin_radii * s.median_radius;
        std::vector<std::size_t> kept_slices;
        for (std::size_t k = 0; k < s.centroid.size(); ++k) {
            const double from_distance = (s.centroid[k] - from.position).norm();
            const bool near_from =
                (from.kind == VesselNodeKind::junction && from_distance < trim_from) ||
                (vertex_root && from_distance < trim_root);
            // Below a junction the level sets run on past the branching point up to the crotch
            // (~1–2 radii): those cross-sections are cut too.
            const Eigen::Vector3d& into = into_junction[static_cast<std::size_t>(br.to)];
            const bool near_to =
                to.kind == VesselNodeKind::junction &&
                ((s.centroid[k] - to.position).norm() < trim_to ||
                 (into.squaredNorm() > 0.0 && (s.centroid[k] - to.position).dot(into) > -trim_to));
            if (!near_from && !near_to) {
                kept_slices.push_back(k);
            }
        }
        const double first_radius =
            kept_slices.empty() ? s.median_radius : s.radius[kept_slices.front()];
        const double last_radius =
            kept_slices.empty() ? s.median_radius : s.radius[kept_slices.back()];
        // (u, arc length) knots of the U -> branch_u map, and the polyline.
        std::vector<double> knot_u{s.u_low}, knot_s{0.0}, slice_s;
        br.centerline.push_back(from.position);
        br.centerline_radius.push_back(first_radius);
        double length = 0.0;
        for (const std::size_t k : kept_slices) {
            length += (s.centroid[k] - br.centerline.back()).norm();
            br.centerline.push_back(s.centroid[k]);
            br.centerline_radius.push_back(s.radius[k]);
            knot_u.push_back(s.u_centre[k]);
            knot_s.push_back(length);
            slice_s.push_back(length);
        }
        length += (to.position - br.centerline.back()).norm();
        br.centerline.push_back(to.position);
        br.centerline_radius.push_back(last_radius);
        knot_u.push_back(std::max(s.u_high, knot_u.back()));
        knot_s.push_back(length);
        br.length = length;
        const double chord = (br.centerline.back() - br.centerline.front()).norm();
        br.tortuosity = chord > 0.0 ? std::max(1.0, length / chord) : 1.0;
        // Radius statistics a margin away from both nodes: junction cross-sections span two
        // vessels, a rounded tip's shrink to its apex.
        const double own = options.junction_margin_radii * s.median_radius;
        // (Past a junction's reach, one more own radius: the blend into the wider vessel.)
        const double margin_from = from.kind == VesselNodeKind::junction ? trim_from + own : own;
        const double margin_to = to.kind == VesselNodeKind::junction ? trim_to + own : own;
        std::vector<double> kept;
        for (std::size_t i = 0; i < kept_slices.size(); ++i) {
            if (slice_s[i] >= margin_from && slice_s[i] <= length - margin_to) {
                kept.push_back(s.radius[kept_slices[i]]);
            }
        }
        if (kept.empty()) {
            for (const std::size_t k : kept_slices) {
                kept.push_back(s.radius[k]);
            }
        }
        if (kept.empty()) {
            kept.push_back(s.median_radius);
        }
        br.radius_mean = std::accumulate(kept.begin(), kept.end(), 0.0) / kept.size();
        br.radius_min = *std::min_element(kept.begin(), kept.end());
        br.radius_max = *std::max_element(kept.begin(), kept.end());
        for (const int v : members[static_cast<std::size_t>(b)]) {
            const double u = std::clamp(U[v], knot_u.front(), knot_u.back());
            const auto it = std::upper_bound(knot_u.begin(), knot_u.end(), u);
            double value = knot_s.back();
            if (it != knot_u.end()) {
                const std::size_t hi = static_cast<std::size_t>(it - knot_u.begin());
                const std::size_t lo = hi - 1;
                const double w =
                    knot_u[hi] > knot_u[lo] ? (u - knot_u[lo]) / (knot_u[hi] - knot_u[lo]) : 0.0;
                value = knot_s[lo] + w * (knot_s[hi] - knot_s[lo]);
            }
            tree.branch_u[v] = value;
        }
    }
    return tree;
}

} // namespace ramus::geometry
