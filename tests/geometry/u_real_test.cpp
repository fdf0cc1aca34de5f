// U on every real mesh of ../shared/data/meshes (skipped when absent), as `ramus param` computes
// it (cleaned, largest component, automatic root; and a source inside a vessel): U ≥ 0, U = 0 at
// the source, and its one-ring minima (u_critical_points.h). The goal is exactly one minimum,
// the source; where that is not reached yet the case says so and is held to what it measures,
// so a regression fails (issue 13).
#include "geometry/io/read_mesh.h"
#include "geometry/mesh/clean.h"
#include "geometry/mesh/topology.h"
#include "geometry/param/parameterize.h"
#include "tests/support/shared_data.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <gtest/gtest.h>
#include <optional>
#include <string>

namespace ramus::geometry {
namespace {

struct UCase {
    const char* name;
    int minima;      // measured one-ring minima of U (1 = the goal)
    double interior; // source inside a vessel: the vertex whose G from the auto root is closest
                     // to this fraction of max G (0: no interior case)
    int interior_minima;
    double min_u = 0.0; // measured min U / max U where it is below 0 (0 = the goal, U ≥ 0)
};

void print_case(const char* name, const char* source, const UCriticalPoints& c, double min_u) {
    std::printf("[u-real] %s %s: minima %d maxima %d saddles %d, min U / max U %.3g%s%s\n", name,
                source, c.minima, c.maxima, c.saddles, min_u,
                c.minima > 1 ? " (one minimum NOT reached)" : "", min_u < 0.0 ? " (U < 0)" : "");
}

// As `ramus param` does: read, clean (largest component), parameterize with features.
Parameterization parameterize_as_param_does(const std::filesystem::path& path, Mesh& mesh) {
    mesh = read_mesh(path);
    clean_mesh(mesh);
    ParameterizeOptions options;
    options.features = true;
    return parameterize(mesh, options);
}

class URealMesh : public ::testing::TestWithParam<UCase> {};

TEST_P(URealMesh, UIsNonNegativeWithItsMinimumAtTheSource) {
    const UCase& c = GetParam();
    const auto path = test::shared_mesh(std::string(c.name) + ".ply");
    RAMUS_REQUIRE_SHARED_FILE(path);
    Mesh mesh;
    const Parameterization p = parameterize_as_param_does(path, mesh);
    ASSERT_EQ(p.roots.size(), 1u);
    EXPECT_EQ(p.U[p.roots[0]], 0.0);
    // A clipped root is its whole loop or cap: U = 0 on all of it (issue 13, source as a set).
    EXPECT_EQ(p.source_vertices(), p.source_set.empty() ? 1 : int(p.source_set.size()));
    for (const int v : p.source_set) {
        EXPECT_EQ(p.U[v], 0.0) << v;
        EXPECT_EQ(p.G[v], 0.0) << v;
    }
    std::printf("[u-real] %s source %s (%d vertices)\n", c.name, p.source_kind.c_str(),
                p.source_vertices());
    const double max_u = p.U.maxCoeff();
    EXPECT_GE(p.U.minCoeff(), c.min_u * max_u);
    print_case(c.name, "auto root", p.critical, p.U.minCoeff() / max_u);
    EXPECT_GE(p.critical.minima, 1);
    EXPECT_LE(p.critical.minima, c.minima);
    if (c.interior > 0.0) {
        Eigen::Index mid = 0;
        (p.G.array() - c.interior * p.G.maxCoeff()).abs().minCoeff(&mid);
        const Parameterization q = p.reroot(int(mid));
        EXPECT_EQ(q.U[mid], 0.0);
        EXPECT_GE(q.U.minCoeff(), 0.0);
        print_case(c.name, "interior source", q.critical, q.U.minCoeff() / q.U.maxCoeff());
        EXPECT_GE(q.critical.minima, 1);
        EXPECT_LE(q.critical.minima, c.interior_minima);
    }
}

INSTANTIATE_TEST_SUITE_P(
    RealMeshes, URealMesh,
    ::testing::Values(
        UCase{"aorta_bifurcation_closed", 1, 0.5, 1}, UCase{"aorta_bifurcation_open", 1, 0.5, 1},
        UCase{"aortic_arch_open", 1, 0.5, 1}, UCase{"carotid_bifurcation_open", 1, 0.5, 1},
        UCase{"cerebral_tree_open", 1, 0.5, 1}, UCase{"coronary_aneurysms_capped", 1, 0.5, 1},
        UCase{"coronary_tree_closed", 1, 0.5, 2}, UCase{"fertility", 1, 0.5, 1},
        UCase{"octopus", 1, 0.5, 1}, UCase{"pulmonary_tree_capped", 1, 0.5, 1}),
    [](const ::testing::TestParamInfo<UCase>& info) { return std::string(info.param.name); });

// U's end-points against root detection's (deliverable 4 of issue 13): each end root detection
// finds (its end-points but the root) is matched, one to one and nearest first, by a U end-point
// on the same boundary loop (a clipped end: both pick some vertex of its rim) or within 2% of
// the bounding-box diagonal (a closed tip's U maximum lies a vessel radius or less from the tip
// vertex root detection picks). The goal is at least 90% on every vessel mesh; `ends`
// holds what is measured where that is not reached, so a regression fails.
struct EndCase {
    const char* name;
    double min_matched; // fraction of root detection's ends matched (0.9 = the goal)
    // The vessel tree's end nodes against the same ends (issue 16): recall and precision as
    // measured (1.0 where every end is found; coronary_tree_closed misses the same capped stub as
    // the U end-points, pulmonary 45 of 46), so a regression fails.
    double min_tree_recall = 0.0, min_tree_precision = 0.0;
};

class UEndsRealMesh : public ::testing::TestWithParam<EndCase> {};

TEST_P(UEndsRealMesh, UEndPointsMatchRootDetectionEnds) {
    const EndCase& c = GetParam();
    const auto path = test::shared_mesh(std::string(c.name) + ".ply");
    RAMUS_REQUIRE_SHARED_FILE(path);
    Mesh mesh;
    const Parameterization p = parameterize_as_param_does(path, mesh);
    const double limit = 0.02 * (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).norm();
    std::vector<int> loop_of(static_cast<std::size_t>(mesh.V.rows()), -1);
    const Topology topology(mesh.F, mesh.V.rows());
    for (std::size_t l = 0; l < topology.boundary_loops().size(); ++l) {
        for (const int v : topology.boundary_loops()[l]) {
            loop_of[static_cast<std::size_t>(v)] = static_cast<int>(l);
        }
    }
    std::vector<int> ends;
    for (const int e : p.endpoints) {
        if (std::find(p.roots.begin(), p.roots.end(), e) == p.roots.end()) {
            ends.push_back(e);
        }
    }
    // One to one, nearest first: `found` vertices matching root detection's ends.
    auto match = [&](const std::vector<int>& found, std::vector<char>& end_used) {
        struct Candidate {
            double distance;
            std::size_t end, found;
        };
        std::vector<Candidate> candidates;
        for (std::size_t i = 0; i < ends.size(); ++i) {
            for (std::size_t j = 0; j < found.size(); ++j) {
                const int a = ends[i], b = found[j];
                const int loop = loop_of[static_cast<std::size_t>(a)];
                const bool same_loop = loop >= 0 && loop == loop_of[static_cast<std::size_t>(b)];
                const double d = same_loop ? 0.0 : (mesh.V.row(a) - mesh.V.row(b)).norm();
                if (d <= limit) {
                    candidates.push_back({d, i, j});
                }
            }
        }
        std::sort(candidates.begin(), candidates.end(),
                  [](const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
        end_used.assign(ends.size(), 0);
        std::vector<char> found_used(found.size(), 0);
        int matched = 0;
        for (const Candidate& m : candidates) {
            if (!end_used[m.end] && !found_used[m.found]) {
                end_used[m.end] = found_used[m.found] = 1;
                ++matched;
            }
        }
        return matched;
    };
    std::vector<char> end_used;
    const int matched = match(p.feature_endpoints, end_used);
    std::printf("[u-ends] %s: %d of %zu root-detection ends matched by a U end-point (%zu U "
                "end-points, %zu unmatched)\n",
                c.name, matched, ends.size(), p.feature_endpoints.size(),
                p.feature_endpoints.size() - std::size_t(matched));
    for (std::size_t i = 0; i < ends.size(); ++i) {
        if (!end_used[i]) {
            std::printf("[u-ends]   unmatched end %d at %.4g %.4g %.4g\n", ends[i],
                        mesh.V(ends[i], 0), mesh.V(ends[i], 1), mesh.V(ends[i], 2));
        }
    }
    ASSERT_FALSE(ends.empty());
    EXPECT_GE(double(matched), c.min_matched * double(ends.size()));

    // The vessel tree from U (issue 16) on the same parameterization: its end nodes against
    // root detection's ends, by the same rule.
    const auto t0 = std::chrono::steady_clock::now();
    const VesselTree tree = p.vessel_tree(mesh);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::vector<int> tree_ends;
    double centerline_length = 0.0;
    for (const VesselNode& node : tree.nodes) {
        if (node.kind == VesselNodeKind::end) {
            tree_ends.push_back(node.vertex);
        }
    }
    for (const VesselBranch& b : tree.branches) {
        centerline_length += b.length;
    }
    std::vector<char> tree_used;
    const int tree_matched = match(tree_ends, tree_used);
    const double recall = double(tree_matched) / double(ends.size());
    const double precision =
        tree_ends.empty() ? 0.0 : double(tree_matched) / double(tree_ends.size());
    std::printf("[tree] %s: %zu nodes (%d junctions, %d ends), %zu branches, centre lines %.4g, "
                "%.1f ms; ends vs root detection: recall %.3f precision %.3f\n",
                c.name, tree.nodes.size(), tree.count(VesselNodeKind::junction),
                tree.count(VesselNodeKind::end), tree.branches.size(), centerline_length, ms,
                recall, precision);
    EXPECT_GE(recall, c.min_tree_recall);
    EXPECT_GE(precision, c.min_tree_precision);
}

INSTANTIATE_TEST_SUITE_P(RealMeshes, UEndsRealMesh,
                         ::testing::Values(EndCase{"aorta_bifurcation_closed", 0.9, 1.0, 1.0},
                                           EndCase{"aorta_bifurcation_open", 0.9, 1.0, 1.0},
                                           EndCase{"aortic_arch_open", 0.9, 1.0, 1.0},
                                           EndCase{"carotid_bifurcation_open", 0.9, 1.0, 1.0},
                                           EndCase{"cerebral_tree_open", 0.9, 1.0, 1.0},
                                           EndCase{"coronary_aneurysms_capped", 0.9, 1.0, 1.0},
                                           EndCase{"coronary_tree_closed", 0.875, 0.875, 1.0},
                                           EndCase{"fertility", 0.0, 0.0, 0.0},
                                           EndCase{"octopus", 0.9, 1.0, 0.875},
                                           EndCase{"pulmonary_tree_capped", 0.9, 0.97, 1.0}),
                         [](const ::testing::TestParamInfo<EndCase>& info) {
                             return std::string(info.param.name);
                         });

} // namespace
} // namespace ramus::geometry
