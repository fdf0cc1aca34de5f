// End-points and branch points from U (paper 4.1): an analytic U on a grid, then the numerics
// helper's compute_u on generated trees with known tips and junctions.
#include "geometry/error.h"
#include "geometry/features/u_features.h"
#include "geometry/param/u_coordinate.h"
#include "geometry/shapes/tube_tree.h"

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
}

struct Case {
    TubeShape shape;
    TubeEnds ends;
    double noise;
    const char* name;
};

class UFeaturesTrees : public ::testing::TestWithParam<Case> {};

void check_tree(const TubeTree& tree, const char* name) {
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
    EXPECT_EQ(junctions_hit, static_cast<int>(tree.junctions.size()));
    EXPECT_EQ(f.branch_points.size(), tree.junctions.size());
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
    check_tree(make_tube_tree(c.shape, o), c.name);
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
                      Case{TubeShape::wide_trunk, TubeEnds::open, 0.0, "wide_open"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(UFeaturesTrees, DemoVesselTree) {
    check_tree(make_demo_vessel_tree(1), "demo");
}

} // namespace
} // namespace ramus::geometry
