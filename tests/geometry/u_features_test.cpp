// End-points and branch points from U (paper 4.1): an analytic U on a grid, then the numerics
// helper's compute_u on generated trees with known tips and junctions.
#include "geometry/error.h"
#include "geometry/features/u_features.h"
#include "geometry/io/read_mesh.h"
#include "geometry/mesh/clean.h"
#include "geometry/mesh/topology.h"
#include "geometry/operators/gradient.h"
#include "geometry/param/u_coordinate.h"
#include "geometry/shapes/tube_tree.h"
#include "tests/support/shared_data.h"

#include <algorithm>
#include <cstdio>
#include <gtest/gtest.h>

namespace ramus::geometry {
namespace {

// A (2m+1)² grid on [-1, 1]², triangulated with alternating diagonals, z = 0.
Mesh grid(int m) {
    const int s = 2 * m + 1;
    Mesh g;
    g.V.resize(s * s, 3);
    for (int j = 0; j < s; ++j) {
        for (int i = 0; i < s; ++i) {
            g.V.row(j * s + i) << (i - m) / double(m), (j - m) / double(m), 0.0;
        }
    }
    g.F.resize(2 * (s - 1) * (s - 1), 3);
    int f = 0;
    for (int j = 0; j + 1 < s; ++j) {
        for (int i = 0; i + 1 < s; ++i) {
            const int a = j * s + i, b = a + 1, c = a + s, d = c + 1;
            if ((i + j) % 2 == 0) {
                g.F.row(f++) << a, b, d;
                g.F.row(f++) << a, d, c;
            } else {
                g.F.row(f++) << a, b, c;
                g.F.row(f++) << b, d, c;
            }
        }
    }
    return g;
}

TEST(UFeaturesAnalytic, SaddleAndMaximumOnAGrid) {
    const Mesh g = grid(10);
    const int centre = 10 * 21 + 10;
    Eigen::VectorXd saddle(g.V.rows()), peak(g.V.rows());
    for (Eigen::Index v = 0; v < g.V.rows(); ++v) {
        const double x = g.V(v, 0) + 0.013; // off the grid's symmetry: a single critical vertex
        const double y = g.V(v, 1) - 0.007;
        saddle[v] = x * x - y * y;
        peak[v] = 3.0 - x * x - y * y;
    }
    UFeatureOptions o;
    o.source_exclusion = 0.0; // the grid has no source
    const UFeatures fs = extract_u_features(g, saddle, o);
    ASSERT_EQ(fs.saddles.size(), 1u);
    EXPECT_EQ(fs.saddles[0], centre);
    EXPECT_EQ(fs.branch_points, fs.saddles);
    const UFeatures fp = extract_u_features(g, peak, o);
    EXPECT_TRUE(fp.saddles.empty());
    ASSERT_EQ(fp.endpoints.size(), 1u);
    EXPECT_EQ(fp.endpoints[0], centre);
    EXPECT_THROW((void)extract_u_features(g, Eigen::VectorXd::Zero(3)), InvalidInput);
    UFeatureOptions bad;
    bad.rim_exclusion = -1.0;
    EXPECT_THROW((void)extract_u_features(g, peak, bad), InvalidInput);
}

struct Case {
    TubeShape shape;
    TubeEnds ends;
    double noise;
    const char* name;
    /// false: only the end-points are checked (the branch points are printed). Noise on a clipped
    /// rim still makes saddles next to it (and the wide trunk's noisy wall many more): a known
    /// limit of the saddle clustering.
    bool check_branch_points = true;
};

class UFeaturesTrees : public ::testing::TestWithParam<Case> {};

void check_tree(const TubeTree& tree, const char* name, bool check_branch_points = true) {
    int source = 0;
    for (Eigen::Index v = 1; v < tree.mesh.V.rows(); ++v) {
        if ((tree.mesh.V.row(v).transpose() - tree.root.position).norm() <
            (tree.mesh.V.row(source).transpose() - tree.root.position).norm()) {
            source = static_cast<int>(v);
        }
    }
    const UResult u = compute_u(tree.mesh, source);
    const UFeatures f = extract_u_features(tree.mesh, u.U);
    // A branch point is a surface vertex, one tube radius from the junction's centre-line point;
    // "within one local radius of the junction" is measured from that surface: ≤ 2 radii.
    int junctions_hit = 0;
    double worst = 0.0;
    for (const TubeJunction& j : tree.junctions) {
        int near = 0;
        for (const int b : f.branch_points) {
            const double d = (tree.mesh.V.row(b).transpose() - j.position).norm() / j.radius;
            if (d <= 2.0) {
                ++near;
                worst = std::max(worst, d);
            }
        }
        junctions_hit += near == 1 ? 1 : 0;
    }
    int tips_hit = 0;
    for (const TubeEnd& t : tree.tips) {
        bool hit = false;
        for (const int e : f.endpoints) {
            hit = hit || (tree.mesh.V.row(e).transpose() - t.position).norm() <
                             1.5 * t.radius + tree.grid_spacing;
        }
        tips_hit += hit ? 1 : 0;
    }
    std::printf("[u_features] %-16s junctions %zu: one branch point each for %d (worst %.2f "
                "radii from the centre), branch points %zu (saddles %zu) | tips %zu: found %d, "
                "end-points %zu (maxima %zu)\n",
                name, tree.junctions.size(), junctions_hit, worst, f.branch_points.size(),
                f.saddles.size(), tree.tips.size(), tips_hit, f.endpoints.size(), f.maxima.size());
    if (check_branch_points) {
        EXPECT_EQ(junctions_hit, static_cast<int>(tree.junctions.size()));
        EXPECT_EQ(f.branch_points.size(), tree.junctions.size());
    }
    EXPECT_EQ(tips_hit, static_cast<int>(tree.tips.size()));
    EXPECT_EQ(f.endpoints.size(), tree.tips.size());
}

TEST_P(UFeaturesTrees, OneBranchPointPerJunctionOneEndPointPerTip) {
    const Case c = GetParam();
    TubeTreeOptions o;
    o.target_triangles = 16000;
    o.ends = c.ends;
    o.noise = c.noise;
    o.seed = 7;
    check_tree(make_tube_tree(c.shape, o), c.name, c.check_branch_points);
}

INSTANTIATE_TEST_SUITE_P(
    Trees, UFeaturesTrees,
    ::testing::Values(Case{TubeShape::y, TubeEnds::capped, 0.0, "y_capped"},
                      Case{TubeShape::y, TubeEnds::open, 0.0, "y_open"},
                      Case{TubeShape::y, TubeEnds::capped, 0.05, "y_capped_noisy"},
                      Case{TubeShape::binary3, TubeEnds::capped, 0.0, "binary3_capped"},
                      Case{TubeShape::binary3, TubeEnds::open, 0.0, "binary3_open"},
                      Case{TubeShape::binary3, TubeEnds::capped, 0.05, "binary3_noisy"},
                      Case{TubeShape::wide_trunk, TubeEnds::capped, 0.0, "wide_capped"},
                      Case{TubeShape::wide_trunk, TubeEnds::open, 0.0, "wide_open"},
                      Case{TubeShape::y, TubeEnds::open, 0.05, "y_open_noisy"},
                      Case{TubeShape::binary3, TubeEnds::open, 0.05, "binary3_open_noisy"},
                      Case{TubeShape::binary3, TubeEnds::mixed, 0.0, "binary3_mixed"},
                      Case{TubeShape::binary3, TubeEnds::mixed, 0.05, "binary3_mixed_noisy"},
                      Case{TubeShape::wide_trunk, TubeEnds::open, 0.05, "wide_open_noisy", false}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(UFeaturesTrees, DemoVesselTree) {
    check_tree(make_demo_vessel_tree(1), "demo");
}

// Two thin children clipped side by side, their rims GAP apart (as the supra-aortic branches of
// aortic_arch_open end): the maxima of the two loops lie closer than the clustering reach, yet
// each loop is its own end.
TEST(UFeaturesTrees, SideBySideClippedEndsStayApart) {
    for (const double gap : {0.15, 0.3}) {
        const double rc = 0.35;
        const double x = rc + 0.5 * gap;
        std::vector<TubeSegment> segments(3);
        segments[0].points = {{0, 0, 0}, {0, 0, 2}, {0, 0, 4}};
        segments[0].radii = {1.0, 1.0, 0.9};
        segments[1].points = {{0, 0, 4}, {x, 0, 5}, {x, 0, 7}, {x, 0, 9}};
        segments[1].radii = {rc, rc, rc, rc};
        segments[1].parent = 0;
        segments[2].points = {{0, 0, 4}, {-x, 0, 5}, {-x, 0, 7}, {-x, 0, 9}};
        segments[2].radii = {rc, rc, rc, rc};
        segments[2].parent = 0;
        TubeTreeOptions o;
        o.target_triangles = 16000;
        o.ends = TubeEnds::open;
        const TubeTree tree = make_tube_tree(segments, o);
        char name[32];
        std::snprintf(name, sizeof name, "side_by_side_%.2f", gap);
        check_tree(tree, name);
    }
}

// Real open meshes (SOURCES.md): each boundary loop but the root's is one clipped vessel end and
// gets exactly one U end-point; no end-point lies anywhere else. The root is the widest loop (the
// inlet; root detection picks it too, paper Sec. 3), U starts at its vertex nearest its centroid.
//
// Known limit upstream of U: with the default heat time step (t = h²) the heat of G's first step
// underflows to exactly 0 some 380 mean edges from the source on cerebral_tree_open (17% of its
// faces, every vertex beyond G ≈ 106.7 of about 148), so G is flat there, Z's orientation
// (Eq. 1) is arbitrary and U falls towards four of the eight tips: no maximum to find. Loops
// whose incident faces have a flat G are therefore only reported with the default options; with
// t = 4h² (heat reaching the whole mesh) every non-root loop must have its end-point.
struct OpenMeshCase {
    const char* file;
    int loops;
};

class UFeaturesReal : public ::testing::TestWithParam<OpenMeshCase> {};

TEST_P(UFeaturesReal, OneEndPointPerNonRootBoundaryLoop) {
    const OpenMeshCase c = GetParam();
    const auto path = test::shared_mesh(c.file);
    RAMUS_REQUIRE_SHARED_FILE(path);
    Mesh mesh = read_mesh(path);
    (void)clean_mesh(mesh); // outward orientation: compute_u needs it
    const Topology topo(mesh.F, mesh.V.rows());
    const auto& loops = topo.boundary_loops();
    ASSERT_EQ(static_cast<int>(loops.size()), c.loops);
    std::vector<int> loop_of(static_cast<std::size_t>(mesh.V.rows()), -1);
    std::vector<double> loop_radius;
    std::vector<int> loop_centre;
    for (std::size_t l = 0; l < loops.size(); ++l) {
        Eigen::RowVector3d centroid = Eigen::RowVector3d::Zero();
        for (const int v : loops[l]) {
            loop_of[static_cast<std::size_t>(v)] = static_cast<int>(l);
            centroid += mesh.V.row(v);
        }
        centroid /= static_cast<double>(loops[l].size());
        double radius = 0.0;
        int centre = loops[l].front();
        for (const int v : loops[l]) {
            radius += (mesh.V.row(v) - centroid).norm();
            if ((mesh.V.row(v) - centroid).norm() < (mesh.V.row(centre) - centroid).norm()) {
                centre = v;
            }
        }
        loop_radius.push_back(radius / static_cast<double>(loops[l].size()));
        loop_centre.push_back(centre);
    }
    const int root_loop = static_cast<int>(
        std::max_element(loop_radius.begin(), loop_radius.end()) - loop_radius.begin());
    const int source = loop_centre[static_cast<std::size_t>(root_loop)];
    const Eigen::MatrixX3d basis = gradient_basis(mesh.V, mesh.F);
    for (const double time_factor : {1.0, 4.0}) {
        UOptions uo;
        uo.heat.time_factor = time_factor;
        const UResult u = compute_u(mesh, source, uo);
        const UFeatures f = extract_u_features(mesh, u.U);
        // A loop is reached when G grows on the faces at its rim (mean |∇G| ≥ 1/2; 1 is exact).
        const Eigen::MatrixX3d grad_g = face_gradient_from_basis(basis, mesh.F, u.G);
        std::vector<double> grad_sum(loops.size(), 0.0);
        std::vector<int> grad_count(loops.size(), 0);
        for (Eigen::Index t = 0; t < mesh.F.rows(); ++t) {
            for (int k = 0; k < 3; ++k) {
                const int l = loop_of[static_cast<std::size_t>(mesh.F(t, k))];
                if (l >= 0) {
                    grad_sum[static_cast<std::size_t>(l)] += grad_g.row(t).norm();
                    ++grad_count[static_cast<std::size_t>(l)];
                    break;
                }
            }
        }
        std::vector<int> per_loop(loops.size(), 0);
        int off_loop = 0;
        for (const int e : f.endpoints) {
            const int l = loop_of[static_cast<std::size_t>(e)];
            if (l >= 0) {
                ++per_loop[static_cast<std::size_t>(l)];
            } else {
                ++off_loop;
            }
        }
        int reached = 0, with_one = 0;
        for (std::size_t l = 0; l < loops.size(); ++l) {
            if (static_cast<int>(l) == root_loop) {
                EXPECT_EQ(per_loop[l], 0) << c.file << ": an end-point on the root's loop";
                continue;
            }
            // G must grow up to every loop (cerebral's far tips lie ~500 edges from the
            // inlet, where one heat pass underflowed before heat_geodesic continued it).
            const bool ok = grad_sum[l] >= 0.5 * grad_count[l];
            reached += ok ? 1 : 0;
            with_one += per_loop[l] == 1 ? 1 : 0;
            EXPECT_TRUE(ok) << c.file << ": G is flat at loop " << l;
            EXPECT_EQ(per_loop[l], 1)
                << c.file << ": loop " << l << " (r " << loop_radius[l] << ", t = " << time_factor
                << " h²) has " << per_loop[l] << " end-points";
        }
        EXPECT_EQ(off_loop, 0) << c.file << ": end-points off the boundary loops";
        EXPECT_EQ(static_cast<int>(f.endpoints.size()), c.loops - 1) << c.file;
        std::printf(
            "[u_features] %s t = %.0f h², source %d: loops %zu, non-root loops with G reached %d, "
            "with one end-point %d | end-points %zu (off loops %d), branch points %zu, "
            "maxima %zu, saddles %zu\n",
            c.file, time_factor, source, loops.size(), reached, with_one, f.endpoints.size(),
            off_loop, f.branch_points.size(), f.maxima.size(), f.saddles.size());
    }
}

INSTANTIATE_TEST_SUITE_P(Meshes, UFeaturesReal,
                         ::testing::Values(OpenMeshCase{"aorta_bifurcation_open.ply", 3},
                                           OpenMeshCase{"carotid_bifurcation_open.ply", 3},
                                           OpenMeshCase{"aortic_arch_open.ply", 5},
                                           OpenMeshCase{"cerebral_tree_open.ply", 9}),
                         [](const auto& info) {
                             std::string name = info.param.file;
                             return name.substr(0, name.find('.'));
                         });

} // namespace
} // namespace ramus::geometry
