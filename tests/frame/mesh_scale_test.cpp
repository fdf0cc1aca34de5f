// measure_mesh (geometry/mesh/mesh_scale.h): r̄ = 2 |volume| / area, the length the world-unit
// style defaults scale with. Analytic: an open cylinder of radius r gives r exactly (up to the
// polygon's inscribed area); its uncapped volume about the centroid is 2/3 of the true volume.
// Orientation: an inward-wound copy has a negative volume and mesh_vertices flips its normals.
// Real meshes (skipped without shared data): r̄ against the root-loop radius of SOURCES.md.
#include "geometry/io/read_mesh.h"
#include "geometry/shapes/primitives.h"
#include "geometry/shapes/tube_tree.h"
#include "passes/frame/demo_scene.h"
#include "passes/frame/frame_renderer.h"
#include "passes/frame/scene_mesh.h"
#include "tests/support/shared_data.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

namespace {

using ramus::geometry::measure_mesh;
using ramus::geometry::MeshScale;

TEST(MeshScale, OpenCylinderRadiusIsExact) {
    const double r = 0.37, h = 9.0;
    const auto mesh = ramus::geometry::make_cylinder(r, h, 128, 64, false);
    const MeshScale m = measure_mesh(mesh.V, mesh.F);
    // A regular 128-gon: area factor sin(2pi/n) n / 2pi, perimeter factor sin(pi/n) n / pi.
    const double n = 128.0, pi = 3.14159265358979;
    const double polygon = (std::sin(2 * pi / n) * n / (2 * pi)) / (std::sin(pi / n) * n / pi);
    EXPECT_EQ(m.boundary_loops, 2);
    EXPECT_NEAR(m.radius, r * polygon, 1e-6 * r);
    EXPECT_NEAR(m.radius, r, 5e-4 * r); // cos(pi / 128) of the inscribed polygon
    // Without the caps the volume about the centroid misses two cones: 1 - 2/3 of the caps' share.
    EXPECT_NEAR(std::abs(m.open_volume) / std::abs(m.volume), 2.0 / 3.0, 1e-3);
    EXPECT_GT(m.volume, 0.0);
}

TEST(MeshScale, ScalesLinearlyAndDetectsInwardWinding) {
    auto mesh = ramus::geometry::make_cylinder(1.0, 6.0, 64, 24, true);
    const MeshScale a = measure_mesh(mesh.V, mesh.F);
    // Closed: r L / (L + r) with the caps' area (r = 1, L = 6).
    EXPECT_NEAR(a.radius, 6.0 / 7.0, 2e-3);
    EXPECT_EQ(a.boundary_loops, 0);
    auto big = mesh;
    big.V *= 1000.0;
    const MeshScale b = measure_mesh(big.V, big.F);
    EXPECT_NEAR(b.radius / a.radius, 1000.0, 1e-6 * 1000.0);
    auto inward = mesh;
    inward.F.col(1).swap(inward.F.col(2));
    const MeshScale c = measure_mesh(inward.V, inward.F);
    EXPECT_TRUE(c.inward());
    EXPECT_FALSE(a.inward());
    EXPECT_NEAR(c.radius, a.radius, 1e-9);
    // mesh_vertices orients the normals outwards either way.
    const auto va = ramus::frame::mesh_vertices(mesh);
    const auto vc = ramus::frame::mesh_vertices(inward);
    for (std::size_t i = 0; i < va.size(); i += 97) {
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(va[i].normal[k], vc[i].normal[k], 1e-6);
        }
    }
}

TEST(MeshScale, DemoTreeIsTheAreaWeightedRadius) {
    const auto tree = ramus::geometry::make_demo_vessel_tree();
    const MeshScale m = measure_mesh(tree.mesh.V, tree.mesh.F);
    // Area-weighted mean of the generator's local radius: r̄ should be close (caps and junctions
    // make the difference).
    const auto normals = ramus::frame::area_weighted_normals(tree.mesh.V, tree.mesh.F);
    (void)normals;
    double wsum = 0.0, rsum = 0.0;
    for (Eigen::Index f = 0; f < tree.mesh.F.rows(); ++f) {
        const Eigen::Vector3d a = tree.mesh.V.row(tree.mesh.F(f, 0));
        const Eigen::Vector3d b = tree.mesh.V.row(tree.mesh.F(f, 1));
        const Eigen::Vector3d c = tree.mesh.V.row(tree.mesh.F(f, 2));
        const double w = 0.5 * (b - a).cross(c - a).norm();
        double r = 0.0;
        for (int k = 0; k < 3; ++k) {
            r += tree.local_radius(tree.mesh.F(f, k)) / 3.0;
        }
        wsum += w;
        rsum += w * r;
    }
    std::printf("[ mesh scale ] demo tree: r̄ %.4f, area-weighted local radius %.4f, area %.2f\n",
                m.radius, rsum / wsum, m.area);
    EXPECT_NEAR(m.radius, rsum / wsum, 0.1 * rsum / wsum);
}

TEST(MeshScale, RealMeshesAgainstTheirRootRadius) {
    struct Case {
        const char* file;
        double root_radius; // SOURCES.md: mean rim distance of the root loop, file units
    };
    const Case cases[] = {{"aorta_bifurcation_open.ply", 7.69},
                          {"carotid_bifurcation_open.ply", 0.0025},
                          {"cerebral_tree_open.ply", 2.77},
                          {"aortic_arch_open.ply", 1.59}};
    int seen = 0;
    for (const Case& c : cases) {
        const auto path = ramus::test::shared_mesh(c.file);
        if (!std::filesystem::exists(path)) {
            continue;
        }
        ++seen;
        const auto mesh = ramus::geometry::read_mesh(path);
        const MeshScale m = measure_mesh(mesh.V, mesh.F);
        std::printf("[ mesh scale ] %-30s r̄ %.5g (root r %.5g, ratio %.2f), loops %d, volume "
                    "%.4g capped / %.4g uncapped (%+.1f%%)%s\n",
                    c.file, m.radius, c.root_radius, m.radius / c.root_radius, m.boundary_loops,
                    m.volume, m.open_volume, 100.0 * (m.open_volume / m.volume - 1.0),
                    m.inward() ? ", inward" : "");
        // A tree's area-weighted radius lies below its root radius but within a small factor.
        EXPECT_GT(m.radius, 0.2 * c.root_radius) << c.file;
        EXPECT_LT(m.radius, 1.2 * c.root_radius) << c.file;
    }
    if (seen == 0) {
        GTEST_SKIP() << "shared meshes not present";
    }
}

} // namespace
