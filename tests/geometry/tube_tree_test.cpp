// Generated tube trees: watertight, manifold, one component, outward, the right Euler
// characteristic, and the ground truth where it was constructed.
#include "geometry/shapes/tube_tree.h"

#include "geometry/error.h"

#include <Eigen/Geometry>
#include <chrono>
#include <gtest/gtest.h>
#include <map>
#include <numeric>
#include <set>

namespace ramus::geometry {
namespace {

struct TopologyFacts {
    int boundary_edges = 0;
    int nonmanifold_edges = 0;
    int inconsistent_edges = 0; // an interior edge traversed the same way by both faces
    int nonmanifold_vertices = 0;
    int components = 0;
    int euler = 0;
    double signed_volume = 0.0;
    int degenerate_faces = 0;
};

TopologyFacts analyse(const Mesh& m) {
    TopologyFacts t;
    std::map<std::pair<int, int>, std::vector<int>> edges; // key (min,max) -> +1/-1 directions
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            const int a = m.F(f, k);
            const int b = m.F(f, (k + 1) % 3);
            edges[std::minmax(a, b)].push_back(a < b ? 1 : -1);
        }
        const Eigen::Vector3d p0 = m.V.row(m.F(f, 0));
        const Eigen::Vector3d p1 = m.V.row(m.F(f, 1));
        const Eigen::Vector3d p2 = m.V.row(m.F(f, 2));
        t.signed_volume += p0.dot(p1.cross(p2)) / 6.0;
        if ((p1 - p0).cross(p2 - p0).norm() < 1e-12) {
            ++t.degenerate_faces;
        }
    }
    for (const auto& [key, dirs] : edges) {
        if (dirs.size() == 1) {
            ++t.boundary_edges;
        } else if (dirs.size() > 2) {
            ++t.nonmanifold_edges;
        } else if (dirs[0] == dirs[1]) {
            ++t.inconsistent_edges;
        }
    }
    // Vertex manifoldness: the faces around each vertex form one fan (connected via edges).
    std::vector<std::vector<int>> vf(static_cast<std::size_t>(m.V.rows()));
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            vf[static_cast<std::size_t>(m.F(f, k))].push_back(static_cast<int>(f));
        }
    }
    for (std::size_t v = 0; v < vf.size(); ++v) {
        const auto& fs = vf[v];
        if (fs.empty()) {
            continue;
        }
        std::vector<int> parent(fs.size());
        std::iota(parent.begin(), parent.end(), 0);
        auto find = [&](int x) {
            while (parent[static_cast<std::size_t>(x)] != x) {
                x = parent[static_cast<std::size_t>(x)];
            }
            return x;
        };
        for (std::size_t i = 0; i < fs.size(); ++i) {
            for (std::size_t j = i + 1; j < fs.size(); ++j) {
                int shared = 0;
                for (int a = 0; a < 3; ++a) {
                    for (int b = 0; b < 3; ++b) {
                        shared += m.F(fs[i], a) == m.F(fs[j], b) ? 1 : 0;
                    }
                }
                if (shared == 2) {
                    parent[static_cast<std::size_t>(find(static_cast<int>(i)))] =
                        find(static_cast<int>(j));
                }
            }
        }
        std::set<int> roots;
        for (std::size_t i = 0; i < fs.size(); ++i) {
            roots.insert(find(static_cast<int>(i)));
        }
        if (roots.size() != 1) {
            ++t.nonmanifold_vertices;
        }
    }
    std::vector<int> parent(static_cast<std::size_t>(m.V.rows()));
    std::iota(parent.begin(), parent.end(), 0);
    std::function<int(int)> find = [&](int x) {
        return parent[static_cast<std::size_t>(x)] == x
                   ? x
                   : parent[static_cast<std::size_t>(x)] =
                         find(parent[static_cast<std::size_t>(x)]);
    };
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
        parent[static_cast<std::size_t>(find(m.F(f, 1)))] = find(m.F(f, 0));
        parent[static_cast<std::size_t>(find(m.F(f, 2)))] = find(m.F(f, 0));
    }
    std::set<int> roots;
    for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
        roots.insert(find(static_cast<int>(v)));
    }
    t.components = static_cast<int>(roots.size());
    t.euler = static_cast<int>(m.V.rows()) - static_cast<int>(edges.size()) +
              static_cast<int>(m.F.rows());
    return t;
}

double nearest_vertex_distance(const Mesh& m, const Eigen::Vector3d& p) {
    return (m.V.rowwise() - p.transpose()).rowwise().norm().minCoeff();
}

struct Case {
    TubeShape shape;
    TubeEnds ends;
    double noise;
    const char* name;
};

class TubeTreeShapes : public ::testing::TestWithParam<Case> {};

TEST_P(TubeTreeShapes, ClosedManifoldOutwardWithGroundTruth) {
    const Case c = GetParam();
    TubeTreeOptions options;
    options.target_triangles = 20000;
    options.ends = c.ends;
    options.noise = c.noise;
    const auto t0 = std::chrono::steady_clock::now();
    const TubeTree tree = make_tube_tree(c.shape, options);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const TopologyFacts t = analyse(tree.mesh);
    int open_ends = tree.root.open ? 1 : 0;
    for (const TubeEnd& e : tree.tips) {
        open_ends += e.open ? 1 : 0;
    }
    std::printf("[tube_tree] %s: %lld V, %lld F, h %.3f, %d loops' edges %d, chi %d, vol %.2f, "
                "%.1f ms\n",
                c.name, static_cast<long long>(tree.mesh.V.rows()),
                static_cast<long long>(tree.mesh.F.rows()), tree.grid_spacing, open_ends,
                t.boundary_edges, t.euler, t.signed_volume, ms);
    EXPECT_EQ(t.nonmanifold_edges, 0);
    EXPECT_EQ(t.nonmanifold_vertices, 0);
    EXPECT_EQ(t.inconsistent_edges, 0);
    EXPECT_EQ(t.components, 1);
    EXPECT_EQ(t.degenerate_faces, 0);
    EXPECT_GT(t.signed_volume, 0.0);
    EXPECT_EQ(t.euler, 2 - open_ends);
    if (open_ends == 0) {
        EXPECT_EQ(t.boundary_edges, 0);
    } else {
        EXPECT_GT(t.boundary_edges, 0);
    }
    // The wide trunk's thin children raise the count above the target (the thinnest tube keeps
    // a minimum number of cells per radius).
    EXPECT_GE(tree.mesh.F.rows(), 15000);
    EXPECT_LE(tree.mesh.F.rows(), c.shape == TubeShape::wide_trunk ? 40000 : 25000);
    ASSERT_EQ(tree.local_radius.size(), tree.mesh.V.rows());

    // Capped tips lie on the surface (within noise + discretization); loop centres lie inside,
    // one radius from the loop's vertices.
    const double tol = 0.1 + c.noise;
    auto check_end = [&](const TubeEnd& e) {
        const double d = nearest_vertex_distance(tree.mesh, e.position);
        if (e.open) {
            EXPECT_NEAR(d, e.radius, (0.15 + c.noise) * e.radius);
        } else {
            EXPECT_LT(d, tol * e.radius + tree.grid_spacing);
        }
    };
    check_end(tree.root);
    for (const TubeEnd& e : tree.tips) {
        check_end(e);
    }
    // Junctions are inside: their nearest surface vertex is about one local radius away.
    for (const TubeJunction& j : tree.junctions) {
        const double d = nearest_vertex_distance(tree.mesh, j.position);
        EXPECT_GT(d, 0.5 * j.radius);
        EXPECT_LT(d, 1.5 * j.radius);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Shapes, TubeTreeShapes,
    ::testing::Values(Case{TubeShape::y, TubeEnds::capped, 0.0, "y_capped"},
                      Case{TubeShape::y, TubeEnds::open, 0.0, "y_open"},
                      Case{TubeShape::y, TubeEnds::mixed, 0.05, "y_mixed_noisy"},
                      Case{TubeShape::binary3, TubeEnds::capped, 0.0, "binary3_capped"},
                      Case{TubeShape::binary3, TubeEnds::open, 0.05, "binary3_open_noisy"},
                      Case{TubeShape::wide_trunk, TubeEnds::capped, 0.0, "wide_capped"},
                      Case{TubeShape::wide_trunk, TubeEnds::open, 0.0, "wide_open"},
                      Case{TubeShape::bent, TubeEnds::capped, 0.0, "bent_capped"},
                      Case{TubeShape::bent, TubeEnds::open, 0.0, "bent_open"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(TubeTree, GroundTruthCounts) {
    const TubeTree y = make_tube_tree(TubeShape::y);
    EXPECT_EQ(y.tips.size(), 2u);
    EXPECT_EQ(y.junctions.size(), 1u);
    const TubeTree b = make_tube_tree(TubeShape::binary3);
    EXPECT_EQ(b.tips.size(), 4u);
    EXPECT_EQ(b.junctions.size(), 3u);
    const TubeTree bent = make_tube_tree(TubeShape::bent);
    EXPECT_EQ(bent.tips.size(), 1u);
    EXPECT_TRUE(bent.junctions.empty());
}

TEST(TubeTree, DemoVesselTreeIsDeterministicClosedAndFast) {
    const auto t0 = std::chrono::steady_clock::now();
    const TubeTree a = make_demo_vessel_tree(1);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const TubeTree b = make_demo_vessel_tree(1);
    const TubeTree c = make_demo_vessel_tree(2);
    const TopologyFacts t = analyse(a.mesh);
    std::printf("[tube_tree] demo seed 1: %lld V, %lld F, %zu tips, %zu junctions, %.1f ms\n",
                static_cast<long long>(a.mesh.V.rows()), static_cast<long long>(a.mesh.F.rows()),
                a.tips.size(), a.junctions.size(), ms);
    EXPECT_EQ(a.mesh.V, b.mesh.V);
    EXPECT_EQ(a.mesh.F, b.mesh.F);
    EXPECT_NE(a.mesh.V.rows(), c.mesh.V.rows());
    EXPECT_EQ(t.boundary_edges, 0);
    EXPECT_EQ(t.nonmanifold_edges, 0);
    EXPECT_EQ(t.nonmanifold_vertices, 0);
    EXPECT_EQ(t.inconsistent_edges, 0);
    EXPECT_EQ(t.components, 1);
    EXPECT_EQ(t.euler, 2);
    EXPECT_GT(t.signed_volume, 0.0);
    EXPECT_GE(a.mesh.F.rows(), 30000);
    EXPECT_LE(a.mesh.F.rows(), 60000);
    EXPECT_EQ(a.tips.size(), 8u);
    EXPECT_EQ(a.junctions.size(), 7u);
    // Radii shrink along the tree.
    for (std::size_t s = 1; s < a.segments.size(); ++s) {
        const auto& seg = a.segments[s];
        EXPECT_LT(seg.radii.front(), a.segments[static_cast<std::size_t>(seg.parent)].radii.back());
    }
}

TEST(TubeTree, RejectsBadInput) {
    EXPECT_THROW((void)make_tube_tree(std::vector<TubeSegment>{}), InvalidInput);
    TubeSegment s;
    s.points = {Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()};
    s.radii = {1.0, -1.0};
    EXPECT_THROW((void)make_tube_tree(std::vector<TubeSegment>{s}), InvalidInput);
    s.radii = {0.2, 0.2};
    TubeTreeOptions o;
    o.target_triangles = 10;
    EXPECT_THROW((void)make_tube_tree(std::vector<TubeSegment>{s}, o), InvalidInput);
    o = {};
    o.open_end_indices = {5};
    EXPECT_THROW((void)make_tube_tree(std::vector<TubeSegment>{s}, o), InvalidInput);
}

} // namespace
} // namespace ramus::geometry
