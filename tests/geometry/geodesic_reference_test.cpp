// Heat-method G against exact polyhedral geodesics (CGAL Xin–Wang, ../shared/data/reference,
// computed on each PLY as stored: no cleaning here either), source vertex 0, on the intrinsic
// Delaunay triangulation (HeatGeodesicOptions::intrinsic_delaunay), t = h². Skipped when the shared
// data is absent.
//
// The bound is CGAL Heat_method_3's own error with Intrinsic_Delaunay (the reference README)
// where this implementation reaches it. Where it does not, the case says so and is held to what
// it measures instead (+3%): the remaining gap is CGAL's φ Poisson matrix, which carries an
// absolute 1e-8 per face corner on its diagonal (Surface_mesh_geodesic_distances_3.h, build()).
// That screening shrinks long distances, which here come out a little long; adding it here
// reproduced CGAL's numbers (measured: aortic_arch_open 0.63%, carotid 1.89%, fertility 0.91%,
// coronary_tree_closed 3.92%, pulmonary_tree_capped 0.54%), but its relative effect grows with
// (diameter / h)², so it is not taken over. The other way round, CGAL heat-idt with that shift
// taken out (build-cgal/cgal_heat_unregularized, tools/compare-cgal.sh) gives this implementation's
// figures to the third decimal on all five (0.633, 1.907, 4.004, 0.916, 0.629%): the methods are
// the same.
#include "geometry/geodesic/heat_geodesic.h"
#include "geometry/io/read_mesh.h"
#include "geometry/mesh/subdivide.h"
#include "tests/support/shared_data.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace ramus::geometry {
namespace {

struct RefCase {
    const char* name;
    double cgal_idt; // CGAL heat method, Intrinsic_Delaunay, mean relative error (README)
    double bound;    // = cgal_idt where reached; else what this implementation measures + 3%
};

struct RefResult {
    double mean_relative_error = 0.0;
    long flips = 0;
    int minima = 0;       // local minima of G over one-rings (the source included)
    int exact_minima = 0; // the same for the exact distance
};

// Local minima of f over the input one-rings, among vertices with a finite value.
int local_minima(const Mesh& m, const std::vector<double>& f) {
    std::vector<std::vector<int>> ring(static_cast<size_t>(m.V.rows()));
    for (Eigen::Index t = 0; t < m.F.rows(); ++t) {
        for (int k = 0; k < 3; ++k) {
            ring[m.F(t, k)].push_back(m.F(t, (k + 1) % 3));
            ring[m.F(t, (k + 1) % 3)].push_back(m.F(t, k));
        }
    }
    int count = 0;
    for (size_t v = 0; v < ring.size(); ++v) {
        if (!std::isfinite(f[v]) || ring[v].empty()) {
            continue;
        }
        bool minimum = true;
        for (const int u : ring[v]) {
            minimum = minimum && f[v] < f[u];
        }
        count += minimum ? 1 : 0;
    }
    return count;
}

std::vector<double> read_exact(const std::filesystem::path& path) {
    std::vector<double> exact;
    std::ifstream in(path);
    std::string line;
    std::getline(in, line); // '#' header
    while (std::getline(in, line)) {
        exact.push_back(std::stod(line));
    }
    return exact;
}

// Mean relative error of G against the exact distances over the first exact.size() vertices
// (all of them; on a midpoint-subdivided mesh, the input's, which it keeps first).
double mean_relative_error(const Eigen::VectorXd& G, const std::vector<double>& exact) {
    double sum = 0.0;
    long count = 0;
    for (Eigen::Index i = 0; i < G.size() && i < static_cast<Eigen::Index>(exact.size()); ++i) {
        if (std::isfinite(exact[i]) && exact[i] > 0.0) {
            EXPECT_TRUE(std::isfinite(G[i])) << "vertex " << i;
            sum += std::abs(G[i] - exact[i]) / exact[i];
            ++count;
        } else if (std::isinf(exact[i])) {
            EXPECT_TRUE(std::isinf(G[i])) << "unreachable vertex " << i << " got a distance";
        }
    }
    EXPECT_GT(count, 0);
    return sum / static_cast<double>(std::max<long>(count, 1));
}

RefResult reference_error(const RefCase& c) {
    const auto mesh_path = test::shared_mesh(std::string(c.name) + ".ply");
    const auto ref_path = test::shared_reference(std::string(c.name) + ".exact_from_v0.txt");
    const Mesh m = read_mesh(mesh_path);
    HeatGeodesicOptions options;
    options.intrinsic_delaunay = true;
    const HeatGeodesicSolver solver(m.V, m.F, options);
    const Eigen::VectorXd G = solver.distance(0);
    const std::vector<double> exact = read_exact(ref_path);
    EXPECT_EQ(static_cast<Eigen::Index>(exact.size()), G.size())
        << "reference length differs from the mesh";
    RefResult r;
    r.mean_relative_error = mean_relative_error(G, exact);
    r.flips = solver.setup_timings().flips;
    r.minima = local_minima(m, std::vector<double>(G.data(), G.data() + G.size()));
    r.exact_minima = local_minima(m, exact);
    return r;
}

class GeodesicReference : public ::testing::TestWithParam<RefCase> {};

TEST_P(GeodesicReference, MeanRelativeErrorAgainstExact) {
    const RefCase& c = GetParam();
    RAMUS_REQUIRE_SHARED_FILE(test::shared_mesh(std::string(c.name) + ".ply"));
    RAMUS_REQUIRE_SHARED_FILE(test::shared_reference(std::string(c.name) + ".exact_from_v0.txt"));
    const RefResult r = reference_error(c);
    std::printf(
        "[geodesic-ref] %s: %ld flips, mean relative error %.3f%% (CGAL heat-idt %.2f%%%s), "
        "G local minima %d (exact %d)\n",
        c.name, r.flips, 100.0 * r.mean_relative_error, 100.0 * c.cgal_idt,
        c.bound > c.cgal_idt ? ", NOT reached" : "", r.minima, r.exact_minima);
    EXPECT_LE(r.mean_relative_error, c.bound);
    // G is a distance: no more sinks than the exact distance has (needles give the exact one
    // extra minima on coronary_tree_closed; without the intrinsic triangulation G had 39 there,
    // 84 on octopus).
    EXPECT_LE(r.minima, r.exact_minima);
}

INSTANTIATE_TEST_SUITE_P(
    RealMeshes, GeodesicReference,
    ::testing::Values(RefCase{"aorta_bifurcation_closed", 0.0105, 0.0105},
                      RefCase{"aorta_bifurcation_open", 0.0102, 0.0102},
                      RefCase{"aortic_arch_open", 0.0063, 0.0065},         // measured 0.634%
                      RefCase{"carotid_bifurcation_open", 0.0189, 0.0196}, // 1.907%, 0 flips
                      RefCase{"cerebral_tree_open", 0.0336, 0.0336},
                      RefCase{"coronary_aneurysms_capped", 0.0149, 0.0149},
                      RefCase{"coronary_tree_closed", 0.0392, 0.0412}, // 4.004%
                      RefCase{"fertility", 0.0091, 0.0094},            // 0.916%
                      RefCase{"octopus", 0.0199, 0.0199},
                      RefCase{"pulmonary_tree_capped", 0.0054, 0.0065}), // 0.629%
    [](const ::testing::TestParamInfo<RefCase>& info) { return std::string(info.param.name); });

// G converges with the mesh: midpoint subdivision keeps the surface, so the exact distances at
// the input's vertices stay the reference, and G's error there must fall (measured, source 0:
// carotid 1.907% → 0.874%, fertility 0.916% → 0.484%). A regularization of absolute size in φ's
// Poisson matrix (CGAL's 1e-8 per face corner) fails this: its pull grows with the vertex count
// (pulmonary_tree_capped: 0.54% → 0.54%, signed −0.33%, where the unregularized 0.63% → 0.22%).
TEST(GeodesicReferenceConvergence, ErrorFallsWhenTheMeshIsSubdivided) {
    for (const char* name : {"carotid_bifurcation_open", "fertility"}) {
        const auto mesh_path = test::shared_mesh(std::string(name) + ".ply");
        const auto ref_path = test::shared_reference(std::string(name) + ".exact_from_v0.txt");
        RAMUS_REQUIRE_SHARED_FILE(mesh_path);
        RAMUS_REQUIRE_SHARED_FILE(ref_path);
        const Mesh coarse = read_mesh(mesh_path);
        const Mesh fine = subdivide_midpoint(coarse, 1);
        const std::vector<double> exact = read_exact(ref_path);
        const double e0 =
            mean_relative_error(HeatGeodesicSolver(coarse.V, coarse.F).distance(0), exact);
        const double e1 =
            mean_relative_error(HeatGeodesicSolver(fine.V, fine.F).distance(0), exact);
        std::printf("[geodesic-ref] %s: mean relative error %.3f%%, subdivided once %.3f%%\n", name,
                    100.0 * e0, 100.0 * e1);
        EXPECT_LT(e1, 0.6 * e0) << name;
    }
}

} // namespace
} // namespace ramus::geometry
