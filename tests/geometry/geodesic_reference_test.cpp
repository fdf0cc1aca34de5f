// Heat-method G against exact polyhedral geodesics (CGAL Xin–Wang, ../shared/data/reference,
// computed on each PLY as stored: no cleaning here either), source vertex 0. Skipped when the
// shared data is absent. Bounds are ~1.5× what this implementation measured (and near CGAL's own
// heat method, quoted in the reference README).
#include "geometry/geodesic/heat_geodesic.h"
#include "geometry/io/read_mesh.h"
#include "tests/support/shared_data.h"

#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <string>

namespace ramus::geometry {
namespace {

struct RefCase {
    const char* name;
    double time_factor;
    double bound; // mean relative error
};

double reference_error(const RefCase& c) {
    const auto mesh_path = test::shared_mesh(std::string(c.name) + ".ply");
    const auto ref_path = test::shared_reference(std::string(c.name) + ".exact_from_v0.txt");
    const Mesh m = read_mesh(mesh_path);
    HeatGeodesicOptions opt;
    opt.time_factor = c.time_factor;
    const Eigen::VectorXd G = HeatGeodesicSolver(m.V, m.F, opt).distance(0);
    std::ifstream in(ref_path);
    std::string line;
    std::getline(in, line); // '#' header
    double sum = 0.0;
    long count = 0, index = 0;
    while (std::getline(in, line) && index < G.size()) {
        const double exact = std::stod(line);
        if (std::isfinite(exact) && exact > 0.0) {
            EXPECT_TRUE(std::isfinite(G[index])) << "vertex " << index;
            sum += std::abs(G[index] - exact) / exact;
            ++count;
        } else if (std::isinf(exact)) {
            EXPECT_TRUE(std::isinf(G[index]))
                << "unreachable vertex " << index << " got a distance";
        }
        ++index;
    }
    EXPECT_EQ(index, G.size()) << "reference length differs from the mesh";
    EXPECT_GT(count, 0);
    return sum / std::max<long>(count, 1);
}

class GeodesicReference : public ::testing::TestWithParam<RefCase> {};

TEST_P(GeodesicReference, MeanRelativeErrorAgainstExact) {
    const RefCase& c = GetParam();
    RAMUS_REQUIRE_SHARED_FILE(test::shared_mesh(std::string(c.name) + ".ply"));
    RAMUS_REQUIRE_SHARED_FILE(test::shared_reference(std::string(c.name) + ".exact_from_v0.txt"));
    const double e = reference_error(c);
    std::printf("[geodesic-ref] %s (t = %g h²): mean relative error %.4f (bound %.4f)\n", c.name,
                c.time_factor, e, c.bound);
    EXPECT_LT(e, c.bound);
}

// coronary_tree_closed and octopus have many obtuse/needle triangles: with t = h² the cotan
// heat step is poor there (32% / 28% mean error; CGAL's heat method without intrinsic Delaunay:
// 6.2% / 10.5%); t = 4h² (HeatGeodesicOptions::time_factor) brings them to ~4% / ~3.3%.
INSTANTIATE_TEST_SUITE_P(
    RealMeshes, GeodesicReference,
    ::testing::Values(RefCase{"aorta_bifurcation_open", 1.0, 0.015},
                      RefCase{"aortic_arch_open", 1.0, 0.01},
                      RefCase{"carotid_bifurcation_open", 1.0, 0.03},
                      RefCase{"coronary_aneurysms_capped", 1.0, 0.02},
                      RefCase{"fertility", 1.0, 0.03}, RefCase{"pulmonary_tree_capped", 1.0, 0.01},
                      RefCase{"coronary_tree_closed", 4.0, 0.06}, RefCase{"octopus", 4.0, 0.05}),
    [](const ::testing::TestParamInfo<RefCase>& info) {
        return std::string(info.param.name) + (info.param.time_factor != 1.0 ? "_t4" : "");
    });

} // namespace
} // namespace ramus::geometry
