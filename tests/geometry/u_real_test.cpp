// U on every real mesh of ../shared/data/meshes (skipped when absent), as `ramus param` computes
// it (cleaned, largest component, automatic root; and a source inside a vessel): U ≥ 0, U = 0 at
// the source, and its one-ring minima (u_critical_points.h). The goal is exactly one minimum,
// the source; where that is not reached yet the case says so and is held to what it measures,
// so a regression fails (issue 13).
#include "geometry/io/read_mesh.h"
#include "geometry/mesh/clean.h"
#include "geometry/param/parameterize.h"
#include "tests/support/shared_data.h"

#include <cstdio>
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

class URealMesh : public ::testing::TestWithParam<UCase> {};

TEST_P(URealMesh, UIsNonNegativeWithItsMinimumAtTheSource) {
    const UCase& c = GetParam();
    const auto path = test::shared_mesh(std::string(c.name) + ".ply");
    RAMUS_REQUIRE_SHARED_FILE(path);
    Mesh mesh = read_mesh(path);
    clean_mesh(mesh);
    ParameterizeOptions options;
    options.features = true;
    const Parameterization p = parameterize(mesh, options);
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

} // namespace
} // namespace ramus::geometry
