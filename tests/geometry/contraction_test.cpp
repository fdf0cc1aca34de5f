// Mesh contraction (Au et al. 2008) on generated tubes: the contracted points gather on the
// known centre lines and the area collapses.
#include "geometry/error.h"
#include "geometry/shapes/tube_tree.h"
#include "geometry/skeleton/mesh_contraction.h"

#include <algorithm>
#include <cstdio>
#include <gtest/gtest.h>

namespace ramus::geometry {
namespace {

double distance_to_centre_lines(const TubeTree& tree, const Eigen::Vector3d& p) {
    double best = std::numeric_limits<double>::infinity();
    for (const TubeSegment& s : tree.segments) {
        for (std::size_t i = 0; i + 1 < s.points.size(); ++i) {
            const Eigen::Vector3d a = s.points[i];
            const Eigen::Vector3d d = s.points[i + 1] - a;
            const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
            best = std::min(best, (p - a - t * d).norm());
        }
    }
    return best;
}

struct Case {
    TubeShape shape;
    ContractionSystem system;
    const char* name;
};

class Contraction : public ::testing::TestWithParam<Case> {};

TEST_P(Contraction, CollapsesOntoCentreLines) {
    const Case c = GetParam();
    TubeTreeOptions topt;
    topt.target_triangles = 12000;
    const TubeTree tree = make_tube_tree(c.shape, topt);
    ContractionOptions options;
    options.system = c.system;
    const ContractionResult r = contract_mesh(tree.mesh, options);
    ASSERT_EQ(r.positions.rows(), tree.mesh.V.rows());
    ASSERT_GE(r.iterations, 3);
    ASSERT_EQ(r.area_ratio.size(), static_cast<std::size_t>(r.iterations));
    ASSERT_GE(r.best_iteration, 3);
    const double best_ratio = r.area_ratio[static_cast<std::size_t>(r.best_iteration) - 1];
    // Before contraction every vertex is one radius from the centre line; after, the bulk is
    // within a third of it (tips retract along their axis, which this distance does not see;
    // a strongly bent tube also shortens towards its centre of curvature, so the bent case only
    // checks the collapse).
    double sum = 0.0;
    int near = 0;
    for (Eigen::Index i = 0; i < r.positions.rows(); ++i) {
        const double d =
            distance_to_centre_lines(tree, r.positions.row(i).transpose()) / tree.local_radius[i];
        sum += d;
        near += d < 0.3 ? 1 : 0;
    }
    const double mean = sum / static_cast<double>(r.positions.rows());
    const double near_fraction = near / static_cast<double>(r.positions.rows());
    std::printf("[contraction] %s: %d iterations, best area ratio %.4f, mean distance/radius %.3f, "
                "%.1f%% within 0.3 r, %.0f + %.0f ms (factorize %.0f)\n",
                c.name, r.iterations, best_ratio, mean, 100.0 * near_fraction, r.setup_ms,
                r.iterate_ms, r.factorize_ms);
    EXPECT_LT(best_ratio, 0.1);
    EXPECT_EQ(best_ratio, *std::min_element(r.area_ratio.begin(), r.area_ratio.end()));
    if (c.shape != TubeShape::bent) {
        EXPECT_LT(mean, 0.3);
        EXPECT_GT(near_fraction, 0.6);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Shapes, Contraction,
    ::testing::Values(Case{TubeShape::y, ContractionSystem::least_squares, "y_least_squares"},
                      Case{TubeShape::y, ContractionSystem::implicit_flow, "y_implicit"},
                      Case{TubeShape::bent, ContractionSystem::least_squares, "bent_least_squares"},
                      Case{TubeShape::bent, ContractionSystem::implicit_flow, "bent_implicit"},
                      Case{TubeShape::binary3, ContractionSystem::implicit_flow,
                           "binary3_implicit"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(ContractionInput, RejectsBadMeshesAndOptions) {
    Mesh empty;
    EXPECT_THROW((void)contract_mesh(empty), InvalidInput);
    Mesh tri;
    tri.V = Eigen::MatrixX3d::Identity(3, 3);
    tri.F = Eigen::MatrixX3i(1, 3);
    tri.F << 0, 1, 5;
    EXPECT_THROW((void)contract_mesh(tri), InvalidInput);
    tri.F << 0, 1, 2;
    ContractionOptions bad;
    bad.max_iterations = 0;
    EXPECT_THROW((void)contract_mesh(tri, bad), InvalidInput);
    tri.V(0, 0) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW((void)contract_mesh(tri), InvalidInput);
}

} // namespace
} // namespace ramus::geometry
