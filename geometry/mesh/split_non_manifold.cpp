#include "geometry/mesh/split_non_manifold.h"

#include <algorithm>
#include <array>
#include <numeric>
#include <span>

namespace ramus::geometry {

namespace {

struct UnionFind {
    std::vector<int> parent;
    explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
    int find(int i) {
        while (parent[static_cast<std::size_t>(i)] != i) {
            const int up = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
            parent[static_cast<std::size_t>(i)] = up;
            i = up;
        }
        return i;
    }
    void join(int a, int b) { parent[static_cast<std::size_t>(find(a))] = find(b); }
};

/// For every edge, the faces joined across it, as pairs (f, g); see the header.
std::vector<std::array<int, 2>> joined_pairs(const Topology& t) {
    std::vector<std::array<int, 2>> pairs;
    UnionFind patch(static_cast<std::size_t>(t.face_count()));
    for (int e = 0; e < t.edge_count(); ++e) {
        const std::span<const int> faces = t.edge_faces(e);
        if (faces.size() == 2) {
            pairs.push_back({faces[0], faces[1]});
            patch.join(faces[0], faces[1]);
        }
    }
    std::vector<int> roots;
    for (int e = 0; e < t.edge_count(); ++e) {
        const std::span<const int> faces = t.edge_faces(e);
        if (faces.size() <= 2) {
            continue;
        }
        roots.clear();
        for (const int f : faces) {
            roots.push_back(patch.find(f));
        }
        for (std::size_t i = 0; i < faces.size(); ++i) {
            if (std::count(roots.begin(), roots.end(), roots[i]) != 2) {
                continue;
            }
            for (std::size_t j = i + 1; j < faces.size(); ++j) {
                if (roots[j] == roots[i]) {
                    pairs.push_back({faces[i], faces[j]});
                }
            }
        }
    }
    return pairs;
}

/// Every vertex gets one copy per fan of faces joined across its edges.
void split_fans(ManifoldSplit& out) {
    const auto n = static_cast<Eigen::Index>(out.origin.size());
    const Topology t(out.F, n);
    if (t.non_manifold_edge_count() == 0 && t.non_manifold_vertex_count() == 0) {
        return;
    }
    // Joined pairs through each vertex: (v, f, g) for both corners of the shared edge.
    std::vector<std::vector<std::array<int, 2>>> at(static_cast<std::size_t>(n));
    const FaceMatrix F = out.F;
    for (const auto& [f, g] : joined_pairs(t)) {
        for (int k = 0; k < 3; ++k) {
            const int v = F(f, k);
            if (!t.is_manifold_vertex(v) && (F(g, 0) == v || F(g, 1) == v || F(g, 2) == v)) {
                at[static_cast<std::size_t>(v)].push_back({f, g});
            }
        }
    }
    for (Eigen::Index v = 0; v < n; ++v) {
        if (t.is_manifold_vertex(static_cast<int>(v))) {
            continue;
        }
        const std::span<const int> faces = t.vertex_faces(static_cast<int>(v));
        const auto slot = [&](int f) {
            return static_cast<int>(std::find(faces.begin(), faces.end(), f) - faces.begin());
        };
        UnionFind fan(faces.size());
        for (const auto& [f, g] : at[static_cast<std::size_t>(v)]) {
            fan.join(slot(f), slot(g));
        }
        // The first fan seen keeps v; every other fan gets a copy.
        std::vector<int> fan_vertex(faces.size(), -1);
        for (std::size_t i = 0; i < faces.size(); ++i) {
            const auto root = static_cast<std::size_t>(fan.find(static_cast<int>(i)));
            if (fan_vertex[root] < 0) {
                fan_vertex[root] =
                    i == 0 ? static_cast<int>(v) : static_cast<int>(out.origin.size());
                if (i != 0) {
                    out.origin.push_back(out.origin[static_cast<std::size_t>(v)]);
                    ++out.vertices_added;
                }
            }
            const int f = faces[i];
            for (int k = 0; k < 3; ++k) {
                if (F(f, k) == v) {
                    out.F(f, k) = fan_vertex[root];
                }
            }
        }
    }
}

} // namespace

ManifoldSplit split_non_manifold(const FaceMatrix& F, Eigen::Index vertex_count) {
    ManifoldSplit out;
    out.F = F;
    out.origin.resize(static_cast<std::size_t>(vertex_count));
    std::iota(out.origin.begin(), out.origin.end(), 0);
    split_fans(out);
    out.non_manifold_edges_left =
        Topology(out.F, static_cast<Eigen::Index>(out.origin.size())).non_manifold_edge_count();
    // Input vertices with at least one copy.
    std::vector<char> split(static_cast<std::size_t>(vertex_count), 0);
    for (std::size_t i = static_cast<std::size_t>(vertex_count); i < out.origin.size(); ++i) {
        split[static_cast<std::size_t>(out.origin[i])] = 1;
    }
    out.vertices_split = std::count(split.begin(), split.end(), 1);
    return out;
}

} // namespace ramus::geometry
