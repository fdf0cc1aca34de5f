// End-points and root by contraction + sphere test (paper Section 3) on generated trees with
// known tips, and on real meshes whose ends are documented in shared/data/meshes/SOURCES.md.
#include "geometry/error.h"
#include "geometry/features/root_detection.h"
#include "geometry/shapes/tube_tree.h"
#include "tests/support/shared_data.h"

#include "geometry/io/read_mesh.h"

#include <cstdio>
#include <gtest/gtest.h>
#include <limits>

namespace ramus::geometry {
namespace {

struct Score {
    int truth = 0;
    int found = 0;    // truth ends matched by a detected end-point
    int detected = 0; // end-points reported
    int false_positives = 0;
    bool root_correct = false;
    [[nodiscard]] double recall() const { return truth > 0 ? double(found) / truth : 0.0; }
    [[nodiscard]] double false_rate() const {
        return detected > 0 ? double(false_positives) / detected : 0.0;
    }
};

// A truth end is matched by an end-point within 1.5 of its radius (a loop is represented by a
// rim vertex, one radius from the loop centre) plus one grid cell.
Score score(const TubeTree& tree, const RootDetection& det) {
    std::vector<TubeEnd> ends{tree.root};
    ends.insert(ends.end(), tree.tips.begin(), tree.tips.end());
    auto matches = [&](const TubeEnd& e, const Endpoint& p) {
        return (p.position - e.position).norm() < 1.5 * e.radius + tree.grid_spacing;
    };
    Score s;
    s.truth = static_cast<int>(ends.size());
    s.detected = static_cast<int>(det.endpoints.size());
    for (const TubeEnd& e : ends) {
        bool hit = false;
        for (const Endpoint& p : det.endpoints) {
            hit = hit || matches(e, p);
        }
        s.found += hit ? 1 : 0;
    }
    for (const Endpoint& p : det.endpoints) {
        bool real = false;
        for (const TubeEnd& e : ends) {
            real = real || matches(e, p);
        }
        s.false_positives += real ? 0 : 1;
    }
    s.root_correct = det.root >= 0 &&
                     matches(tree.root, det.endpoints[static_cast<std::size_t>(det.root)]) &&
                     det.root_vertex == det.endpoints[static_cast<std::size_t>(det.root)].vertex;
    return s;
}

struct Case {
    TubeShape shape;
    TubeEnds ends;
    double noise;
    const char* name;
};

class RootDetectionShapes : public ::testing::TestWithParam<Case> {};

TEST_P(RootDetectionShapes, FindsEveryTipAndTheTrunk) {
    const Case c = GetParam();
    TubeTreeOptions topt;
    topt.target_triangles = 16000;
    topt.ends = c.ends;
    topt.noise = c.noise;
    topt.seed = 7;
    const TubeTree tree = make_tube_tree(c.shape, topt);
    const RootDetection det = detect_root(tree.mesh);
    const Score s = score(tree, det);
    std::printf("[root_detection] %-22s V %6lld  ends %d  found %d  recall %5.1f%%  detected %d  "
                "false %d (%4.1f%%)  root %s  | contraction %.0f ms (%d it), sphere %.0f ms, "
                "curvature %.1f ms\n",
                c.name, static_cast<long long>(tree.mesh.V.rows()), s.truth, s.found,
                100.0 * s.recall(), s.detected, s.false_positives, 100.0 * s.false_rate(),
                s.root_correct ? "correct" : "WRONG", det.timings.contraction_ms,
                det.contraction_iterations, det.timings.sphere_test_ms, det.timings.curvature_ms);
    if (c.noise == 0.0) {
        EXPECT_EQ(s.found, s.truth);
    } else {
        EXPECT_GE(s.recall(), 0.9);
    }
    EXPECT_LE(s.false_rate(), 0.10);
    EXPECT_TRUE(s.root_correct);
    ASSERT_EQ(det.candidates.size(), static_cast<std::size_t>(tree.mesh.V.rows()));
    EXPECT_EQ(det.contracted.rows(), tree.mesh.V.rows());
    for (const Endpoint& p : det.endpoints) {
        ASSERT_GE(p.vertex, 0);
        ASSERT_LT(p.vertex, tree.mesh.V.rows());
        EXPECT_EQ(p.position, tree.mesh.V.row(p.vertex).transpose());
        const bool open_mesh = c.ends != TubeEnds::capped;
        if (!open_mesh) {
            // Rounded tips, or the generator's planar trunk end (a flat cap): no loops.
            EXPECT_NE(p.kind, EndpointKind::loop);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(
    Trees, RootDetectionShapes,
    ::testing::Values(Case{TubeShape::y, TubeEnds::capped, 0.0, "y_capped"},
                      Case{TubeShape::y, TubeEnds::open, 0.0, "y_open"},
                      Case{TubeShape::y, TubeEnds::mixed, 0.0, "y_mixed"},
                      Case{TubeShape::y, TubeEnds::capped, 0.05, "y_capped_noisy"},
                      Case{TubeShape::binary3, TubeEnds::capped, 0.0, "binary3_capped"},
                      Case{TubeShape::binary3, TubeEnds::open, 0.0, "binary3_open"},
                      Case{TubeShape::binary3, TubeEnds::mixed, 0.0, "binary3_mixed"},
                      Case{TubeShape::binary3, TubeEnds::capped, 0.05, "binary3_capped_noisy"},
                      Case{TubeShape::binary3, TubeEnds::open, 0.05, "binary3_open_noisy"},
                      Case{TubeShape::wide_trunk, TubeEnds::capped, 0.0, "wide_capped"},
                      Case{TubeShape::wide_trunk, TubeEnds::open, 0.0, "wide_open"},
                      Case{TubeShape::wide_trunk, TubeEnds::mixed, 0.0, "wide_mixed"},
                      Case{TubeShape::wide_trunk, TubeEnds::capped, 0.05, "wide_capped_noisy"},
                      Case{TubeShape::bent, TubeEnds::capped, 0.0, "bent_capped"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(RootDetection, DemoVesselTree) {
    const TubeTree tree = make_demo_vessel_tree(1);
    const RootDetection det = detect_root(tree.mesh);
    const Score s = score(tree, det);
    std::printf("[root_detection] demo tree: ends %d found %d, detected %d, false %d, root %s, "
                "%.0f ms total\n",
                s.truth, s.found, s.detected, s.false_positives,
                s.root_correct ? "correct" : "WRONG", det.timings.total_ms);
    EXPECT_EQ(s.found, s.truth);
    EXPECT_LE(s.false_rate(), 0.10);
    EXPECT_TRUE(s.root_correct);
}

TEST(RootDetection, RejectsBadInput) {
    EXPECT_THROW((void)detect_root(Mesh{}), InvalidInput);
    const TubeTree tree = make_tube_tree(TubeShape::bent, {.target_triangles = 2000});
    RootDetectionOptions bad;
    bad.k = -1.0;
    EXPECT_THROW((void)detect_root(tree.mesh, bad), InvalidInput);
}

// Real meshes: the documented ends (SOURCES.md) and root. `endpoints_max` > 0 where the count
// is documented as approximate (then [endpoints, endpoints_max]); `root_alt` where either of two
// ends is the documented root (the coronary stub's two caps).
struct RealCase {
    const char* file;
    int endpoints;
    Eigen::Vector3d root;
    double root_radius;
    int endpoints_max = 0;
    Eigen::Vector3d root_alt = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
};

class RootDetectionReal : public ::testing::TestWithParam<RealCase> {};

TEST_P(RootDetectionReal, DocumentedEndsAndRoot) {
    const RealCase c = GetParam();
    const auto path = test::shared_mesh(c.file);
    RAMUS_REQUIRE_SHARED_FILE(path);
    const Mesh mesh = read_mesh(path);
    const RootDetection det = detect_root(mesh);
    ASSERT_GE(det.root, 0);
    const Endpoint& root = det.endpoints[static_cast<std::size_t>(det.root)];
    double off = (root.position - c.root).norm();
    if (c.root_alt.allFinite()) {
        off = std::min(off, (root.position - c.root_alt).norm());
    }
    std::printf("[root_detection] %s: %zu end-points (documented %d), root vertex %d at (%.4g, "
                "%.4g, %.4g), %.2f radii from the documented root | contraction %.0f ms, sphere "
                "%.0f ms, curvature %.1f ms\n",
                c.file, det.endpoints.size(), c.endpoints, det.root_vertex, root.position.x(),
                root.position.y(), root.position.z(), off / c.root_radius,
                det.timings.contraction_ms, det.timings.sphere_test_ms, det.timings.curvature_ms);
    if (c.endpoints_max > 0) {
        EXPECT_GE(static_cast<int>(det.endpoints.size()), c.endpoints);
        EXPECT_LE(static_cast<int>(det.endpoints.size()), c.endpoints_max);
    } else {
        EXPECT_EQ(static_cast<int>(det.endpoints.size()), c.endpoints);
    }
    EXPECT_LT(off, 1.5 * c.root_radius);
}

INSTANTIATE_TEST_SUITE_P(
    Meshes, RootDetectionReal,
    ::testing::Values(
        RealCase{"aorta_bifurcation_open.ply", 3, {221.0, 177.8, 21.0}, 7.69},
        RealCase{"aorta_bifurcation_closed.ply", 3, {221.0, 178.0, 21.0}, 7.69},
        RealCase{"carotid_bifurcation_open.ply", 3, {0.0588, 0.0625, 0.0811}, 0.0025},
        RealCase{"cerebral_tree_open.ply", 9, {22.33, 11.72, 50.50}, 2.77},
        RealCase{"aortic_arch_open.ply", 5, {12.65, 14.88, 7.66}, 1.59},
        // Flat-capped SimVascular models: the root end contracts to a junction
        // (coronaries leave right behind it), so only flat-cap detection sees it.
        // The stub's two caps (r ~1.6) are both the documented root; ~7 coronary
        // ends (approximate in SOURCES.md).
        RealCase{
            "coronary_tree_closed.ply", 8, {76.47, 105.9, 111.1}, 1.6, 10, {78.42, 106.4, 110.2}},
        // 9 planar caps (ModelFaceID); the root is the ascending-aorta inlet.
        RealCase{"coronary_aneurysms_capped.ply", 9, {-0.76, 0.67, -16.05}, 1.24, 10}),
    [](const auto& info) {
        std::string name = info.param.file;
        return name.substr(0, name.find('.'));
    });

// Root detection on a simplified proxy (RootProxyOptions, forced here; by default meshes of
// 100k triangles and more use it) against the detection on the mesh itself (proxy off): the same
// end-points (each of the same kind and within 1.5 of its radius, plus one mean edge, of one on
// the proxy; rim ends carry the input's vertex sets) and the same root, on every real mesh and
// on a finely resolved generated tree.
void expect_proxy_matches_full(const Mesh& mesh, const char* name) {
    RootDetectionOptions off;
    off.proxy.min_triangles = 0;
    const RootDetection full = detect_root(mesh, off);
    RootDetectionOptions forced;
    forced.proxy.min_triangles = 1;
    const RootDetection proxy = detect_root(mesh, forced);
    double edge = 0.0;
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
        edge += (mesh.V.row(mesh.F(f, 0)) - mesh.V.row(mesh.F(f, 1))).norm();
    }
    edge /= double(mesh.F.rows());
    std::printf("[root_proxy] %s: %lld -> %ld triangles (error %.3g), ends %zu / %zu, "
                "contraction %.0f -> %.0f ms, total %.0f -> %.0f ms\n",
                name, static_cast<long long>(mesh.F.rows()), proxy.proxy_triangles,
                proxy.proxy_error, full.endpoints.size(), proxy.endpoints.size(),
                full.timings.contraction_ms, proxy.timings.contraction_ms, full.timings.total_ms,
                proxy.timings.total_ms);
    EXPECT_GT(proxy.proxy_triangles, 0);
    EXPECT_LT(proxy.proxy_triangles, mesh.F.rows());
    ASSERT_EQ(proxy.endpoints.size(), full.endpoints.size()) << name;
    const auto same = [&](const Endpoint& a, const Endpoint& b) {
        return a.kind == b.kind && (a.position - b.position).norm() <= 1.5 * a.radius + edge &&
               (a.kind == EndpointKind::cap || a.vertices == b.vertices);
    };
    for (const Endpoint& e : full.endpoints) {
        bool found = false;
        for (const Endpoint& q : proxy.endpoints) {
            found = found || same(e, q);
        }
        EXPECT_TRUE(found) << name << ": no proxy end-point for the end at vertex " << e.vertex;
    }
    ASSERT_GE(full.root, 0);
    ASSERT_GE(proxy.root, 0);
    EXPECT_TRUE(
        same(full.endpoints[std::size_t(full.root)], proxy.endpoints[std::size_t(proxy.root)]))
        << name << ": root " << full.root_vertex << " vs " << proxy.root_vertex;
    ASSERT_EQ(proxy.contracted.rows(), mesh.V.rows());
    ASSERT_EQ(proxy.candidates.size(), static_cast<std::size_t>(mesh.V.rows()));
}

TEST(RootDetectionProxy, GeneratedTreeSameEndsAndRoot) {
    for (const TubeEnds ends : {TubeEnds::capped, TubeEnds::open, TubeEnds::mixed}) {
        TubeTreeOptions topt;
        topt.target_triangles = 60000;
        topt.ends = ends;
        topt.seed = 7;
        const TubeTree tree = make_tube_tree(TubeShape::binary3, topt);
        expect_proxy_matches_full(tree.mesh, "binary3");
    }
}

class RootDetectionProxyReal : public ::testing::TestWithParam<const char*> {};

TEST_P(RootDetectionProxyReal, SameEndsAndRootAsTheFullMesh) {
    const auto path = test::shared_mesh(GetParam());
    RAMUS_REQUIRE_SHARED_FILE(path);
    expect_proxy_matches_full(read_mesh(path), GetParam());
}

INSTANTIATE_TEST_SUITE_P(Meshes, RootDetectionProxyReal,
                         ::testing::Values("aorta_bifurcation_open.ply",
                                           "aorta_bifurcation_closed.ply",
                                           "carotid_bifurcation_open.ply", "cerebral_tree_open.ply",
                                           "aortic_arch_open.ply", "coronary_tree_closed.ply",
                                           "coronary_aneurysms_capped.ply",
                                           "pulmonary_tree_capped.ply"),
                         [](const auto& info) {
                             std::string name = info.param;
                             return name.substr(0, name.find('.'));
                         });

} // namespace
} // namespace ramus::geometry
