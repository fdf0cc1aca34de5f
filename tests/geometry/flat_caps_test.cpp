// Flat caps (planar discs with a sharp rim, geometry/features/flat_caps.h) on primitives with
// known answers, and on the real SimVascular models whose caps SOURCES.md lists.
#include "geometry/error.h"
#include "geometry/features/flat_caps.h"
#include "geometry/io/read_mesh.h"
#include "geometry/shapes/primitives.h"
#include "tests/support/shared_data.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

namespace ramus::geometry {
namespace {

TEST(FlatCaps, CappedCylinderHasTwoDiscsOfItsRadius) {
    const double radius = 1.5;
    const double height = 6.0;
    const int segments = 48;
    const Mesh mesh = make_cylinder(radius, height, segments, 24, true, 3);
    const Topology topo(mesh.F, mesh.V.rows());
    const std::vector<FlatCap> caps = find_flat_caps(mesh, topo);
    ASSERT_EQ(caps.size(), 2u);
    double z_seen[2] = {-1.0, -1.0};
    for (std::size_t i = 0; i < caps.size(); ++i) {
        const FlatCap& cap = caps[i];
        // The rim is the cylinder's end circle: its vertices lie at exactly `radius`.
        EXPECT_EQ(static_cast<int>(cap.rim.size()), segments);
        EXPECT_NEAR(cap.radius, radius, 1e-9);
        EXPECT_NEAR(std::abs(cap.normal.z()), 1.0, 1e-9);
        EXPECT_NEAR(cap.centroid.x(), 0.0, 1e-9);
        EXPECT_NEAR(cap.centroid.y(), 0.0, 1e-9);
        EXPECT_NEAR(cap.rim_angle_deg, 90.0, 1e-6);
        // A regular 48-gon fills its circumscribed circle to 99.7%.
        EXPECT_NEAR(cap.area / (M_PI * radius * radius), 0.997, 0.002);
        // 3 rings of `segments` triangles/quads: 48 + 2·2·48 faces, 2·48 + 1 vertices.
        EXPECT_EQ(cap.faces.size(), static_cast<std::size_t>(segments * 5));
        EXPECT_EQ(cap.vertices.size(), static_cast<std::size_t>(segments * 3 + 1));
        EXPECT_TRUE(std::is_sorted(cap.vertices.begin(), cap.vertices.end()));
        z_seen[i] = cap.centroid.z();
    }
    EXPECT_NEAR(std::min(z_seen[0], z_seen[1]), 0.0, 1e-9);
    EXPECT_NEAR(std::max(z_seen[0], z_seen[1]), height, 1e-9);
}

TEST(FlatCaps, NoCapsOnSmoothOrOpenSurfaces) {
    const Mesh sphere = make_icosphere(1.0, 4);
    EXPECT_TRUE(find_flat_caps(sphere, Topology(sphere.F, sphere.V.rows())).empty());
    // Open ends are boundary loops, not caps; the straight wall is planar along its generators
    // only in thin strips, which fill no disc.
    const Mesh open = make_cylinder(1.0, 4.0, 32, 16, false);
    EXPECT_TRUE(find_flat_caps(open, Topology(open.F, open.V.rows())).empty());
    const Mesh torus = make_torus(2.0, 0.5, 48, 16);
    EXPECT_TRUE(find_flat_caps(torus, Topology(torus.F, torus.V.rows())).empty());
}

TEST(FlatCaps, RejectsBadOptionsAndForeignTopology) {
    const Mesh mesh = make_cylinder(1.0, 2.0, 16, 4, true);
    const Topology topo(mesh.F, mesh.V.rows());
    FlatCapOptions bad;
    bad.min_disc_fill = 2.0;
    EXPECT_THROW((void)find_flat_caps(mesh, topo, bad), InvalidInput);
    const Mesh other = make_icosphere(1.0, 1);
    EXPECT_THROW((void)find_flat_caps(mesh, Topology(other.F, other.V.rows())), InvalidInput);
}

// SOURCES.md: coronary_aneurysms_capped has 9 planar caps (ModelFaceID) with known centroids
// and radii; pulmonary_tree_capped about 47, the inlet of r 1.24 the largest.
TEST(FlatCaps, SimVascularCapsAsDocumented) {
    const auto path = test::shared_mesh("coronary_aneurysms_capped.ply");
    RAMUS_REQUIRE_SHARED_FILE(path);
    const Mesh mesh = read_mesh(path);
    const std::vector<FlatCap> caps = find_flat_caps(mesh, Topology(mesh.F, mesh.V.rows()));
    struct Documented {
        Eigen::Vector3d centroid;
        double radius;
    };
    const Documented documented[] = {
        {{-0.76, 0.67, -16.05}, 1.24},  {{-1.03, -4.05, -25.12}, 0.88},
        {{1.39, -0.17, -7.04}, 0.56},   {{-0.96, -0.69, -7.05}, 0.47},
        {{-1.56, -1.99, -7.04}, 0.44},  {{-6.63, 4.95, -19.63}, 0.11},
        {{-5.32, 6.27, -20.66}, 0.11},  {{-3.83, -2.41, -16.93}, 0.067},
        {{-5.40, -1.07, -17.22}, 0.029}};
    ASSERT_EQ(caps.size(), std::size(documented));
    for (const Documented& d : documented) {
        const auto it =
            std::min_element(caps.begin(), caps.end(), [&](const auto& a, const auto& b) {
                return (a.centroid - d.centroid).norm() < (b.centroid - d.centroid).norm();
            });
        EXPECT_LT((it->centroid - d.centroid).norm(), 0.05 + 0.1 * d.radius);
        EXPECT_NEAR(it->radius, d.radius, 0.01 + 0.1 * d.radius);
    }
    std::printf("[flat_caps] coronary_aneurysms_capped: %zu caps, largest r %.3f\n", caps.size(),
                caps.front().radius);
}

} // namespace
} // namespace ramus::geometry
