#include "geometry/features/mesh_graph.h"

#include "geometry/error.h"
#include "geometry/operators/triangle_geometry.h"

#include <Eigen/Geometry>
#include <unordered_map>

#include <algorithm>
#include <map>
#include <utility>

namespace ramus::geometry::features_detail {

namespace {

void check_indices(const Eigen::MatrixX3i& F, Eigen::Index n) {
    if (F.size() > 0 && (F.minCoeff() < 0 || F.maxCoeff() >= n)) {
        throw InvalidInput("mesh: face index out of range");
    }
}

} // namespace

VertexGraph vertex_graph(const Eigen::MatrixX3i& F, Eigen::Index vertex_count) {
    check_indices(F, vertex_count);
    std::vector<std::pair<int, int>> edges;
    edges.reserve(static_cast<std::size_t>(F.rows()) * 6);
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            const int a = F(f, k);
            const int b = F(f, (k + 1) % 3);
            edges.emplace_back(a, b);
            edges.emplace_back(b, a);
        }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    VertexGraph g;
    g.start.assign(static_cast<std::size_t>(vertex_count) + 1, 0);
    g.adj.resize(edges.size());
    for (std::size_t e = 0; e < edges.size(); ++e) {
        ++g.start[static_cast<std::size_t>(edges[e].first) + 1];
        g.adj[e] = edges[e].second;
    }
    for (std::size_t i = 0; i + 1 < g.start.size(); ++i) {
        g.start[i + 1] += g.start[i];
    }
    return g;
}

std::vector<std::vector<int>> boundary_loops(const Eigen::MatrixX3i& F, Eigen::Index vertex_count) {
    check_indices(F, vertex_count);
    // Undirected edges with their directed origin; a run of length one is a boundary edge.
    struct HalfEdge {
        int lo;
        int hi;
        int from;
        int to;
    };
    std::vector<HalfEdge> half;
    half.reserve(static_cast<std::size_t>(F.rows()) * 3);
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            const int a = F(f, k);
            const int b = F(f, (k + 1) % 3);
            half.push_back({std::min(a, b), std::max(a, b), a, b});
        }
    }
    std::sort(half.begin(), half.end(), [](const HalfEdge& x, const HalfEdge& y) {
        return x.lo != y.lo ? x.lo < y.lo : x.hi < y.hi;
    });
    std::multimap<int, int> next;
    for (std::size_t i = 0; i < half.size();) {
        std::size_t j = i + 1;
        while (j < half.size() && half[j].lo == half[i].lo && half[j].hi == half[i].hi) {
            ++j;
        }
        if (j - i == 1) {
            next.emplace(half[i].from, half[i].to);
        }
        i = j;
    }
    std::vector<std::vector<int>> loops;
    while (!next.empty()) {
        auto it = next.begin();
        const int first = it->first;
        std::vector<int> loop{first};
        int current = it->second;
        next.erase(it);
        while (current != first) {
            loop.push_back(current);
            auto nx = next.find(current);
            if (nx == next.end()) {
                break; // open chain (non-manifold boundary): keep what was walked
            }
            current = nx->second;
            next.erase(nx);
        }
        loops.push_back(std::move(loop));
    }
    return loops;
}

OrderedRings ordered_rings(const Eigen::MatrixX3i& F, Eigen::Index vertex_count) {
    check_indices(F, vertex_count);
    const auto n = static_cast<std::size_t>(vertex_count);
    // Per vertex its incident faces as directed "wedges": for corner v of face (v, a, b) the
    // wedge a→b. A closed fan chains wedges a→b, b→c, ... back to a.
    std::vector<int> wstart(n + 1, 0);
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            ++wstart[static_cast<std::size_t>(F(f, k)) + 1];
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        wstart[i + 1] += wstart[i];
    }
    std::vector<std::pair<int, int>> wedges(static_cast<std::size_t>(wstart[n]));
    std::vector<int> fill(wstart.begin(), wstart.end() - 1);
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            const int v = F(f, k);
            wedges[static_cast<std::size_t>(fill[static_cast<std::size_t>(v)]++)] = {
                F(f, (k + 1) % 3), F(f, (k + 2) % 3)};
        }
    }
    OrderedRings out;
    out.start.assign(n + 1, 0);
    out.closed.assign(n, 0);
    out.ring.reserve(wedges.size() + n);
    std::vector<char> used;
    for (std::size_t v = 0; v < n; ++v) {
        out.start[v] = static_cast<int>(out.ring.size());
        const int b = wstart[v];
        const int e = wstart[v + 1];
        if (b == e) {
            continue;
        }
        used.assign(static_cast<std::size_t>(e - b), 0);
        auto find_from = [&](int a) {
            for (int w = b; w < e; ++w) {
                if (!used[static_cast<std::size_t>(w - b)] &&
                    wedges[static_cast<std::size_t>(w)].first == a) {
                    return w;
                }
            }
            return -1;
        };
        // Start at a wedge with no predecessor (boundary fan) if there is one.
        int w0 = b;
        for (int w = b; w < e; ++w) {
            const int a = wedges[static_cast<std::size_t>(w)].first;
            bool has_pred = false;
            for (int u = b; u < e; ++u) {
                has_pred = has_pred || wedges[static_cast<std::size_t>(u)].second == a;
            }
            if (!has_pred) {
                w0 = w;
                break;
            }
        }
        used[static_cast<std::size_t>(w0 - b)] = 1;
        const int first = wedges[static_cast<std::size_t>(w0)].first;
        out.ring.push_back(first);
        int current = wedges[static_cast<std::size_t>(w0)].second;
        int walked = 1;
        bool closed = false;
        while (true) {
            if (current == first) {
                closed = true;
                break;
            }
            out.ring.push_back(current);
            const int w = find_from(current);
            if (w < 0) {
                break;
            }
            used[static_cast<std::size_t>(w - b)] = 1;
            ++walked;
            current = wedges[static_cast<std::size_t>(w)].second;
        }
        out.closed[v] = (closed && walked == e - b) ? 1 : 0;
    }
    out.start[n] = static_cast<int>(out.ring.size());
    return out;
}

double mean_edge_length(const Eigen::MatrixX3d& V, const VertexGraph& graph) {
    double sum = 0.0;
    std::size_t count = 0;
    for (std::size_t v = 0; v + 1 < graph.start.size(); ++v) {
        for (int k = graph.start[v]; k < graph.start[v + 1]; ++k) {
            const int u = graph.adj[static_cast<std::size_t>(k)];
            if (u > static_cast<int>(v)) {
                sum += (V.row(static_cast<Eigen::Index>(v)) - V.row(u)).norm();
                ++count;
            }
        }
    }
    return count > 0 ? sum / static_cast<double>(count) : 0.0;
}

// |area-weighted mean of H|, H = (L·x)·n / (2A) the signed cotan mean curvature, over the vertices
// within `radius` of `seed` that are reachable from it on the mesh (at least its one-ring).
double averaged_mean_curvature(const Mesh& mesh, const VertexGraph& graph,
                               const std::vector<std::vector<int>>& vertex_faces,
                               const std::vector<char>& skip, int seed, double radius) {
    const Eigen::Vector3d x0 = mesh.V.row(seed).transpose();
    std::vector<int> region{seed};
    std::unordered_map<int, int> index{{seed, 0}};
    for (std::size_t q = 0; q < region.size(); ++q) {
        const int v = region[q];
        for (int k = graph.start[static_cast<std::size_t>(v)];
             k < graph.start[static_cast<std::size_t>(v) + 1]; ++k) {
            const int u = graph.adj[static_cast<std::size_t>(k)];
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
        for (const int f : vertex_faces[static_cast<std::size_t>(v)]) {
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
        for (const int f : vertex_faces[static_cast<std::size_t>(region[r])]) {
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
    // Signed values average noise out where |H| would accumulate it.
    return weight > 0.0 ? std::abs(sum / weight) : 0.0;
}

std::vector<std::vector<int>> vertex_faces(const Eigen::MatrixX3i& F, Eigen::Index vertex_count) {
    check_indices(F, vertex_count);
    std::vector<std::vector<int>> out(static_cast<std::size_t>(vertex_count));
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            out[static_cast<std::size_t>(F(f, k))].push_back(static_cast<int>(f));
        }
    }
    return out;
}

} // namespace ramus::geometry::features_detail
