// Analytic test surfaces: counts, closedness (every edge in two faces), outward orientation.
#include "geometry/error.h"
#include "geometry/shapes/primitives.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <map>
#include <utility>

namespace ramus::geometry {
namespace {

double signed_volume(const Mesh& m) {
    double v = 0.0;
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
        const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)),
                              c = m.V.row(m.F(f, 2));
        v += a.dot(b.cross(c)) / 6.0;
    }
    return v;
}

// Directed-edge counts: consistent orientation means every directed edge appears at most once;
// returns the number of boundary (unpaired) edges.
int boundary_edges(const Mesh& m) {
    std::map<std::pair<int, int>, int> directed;
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
            EXPECT_EQ(++directed[std::make_pair(a, b)], 1)
                << "inconsistent orientation at edge " << a << "-" << b;
        }
    }
    int open = 0;
    for (const auto& [e, n] : directed) {
        open += directed.count({e.second, e.first}) == 0 ? 1 : 0;
    }
    return open;
}

TEST(Primitives, IcosphereClosedOutwardOnTheSphere) {
    const Mesh m = make_icosphere(2.0, 3);
    EXPECT_EQ(m.V.rows(), 10 * 64 + 2);
    EXPECT_EQ(m.F.rows(), 20 * 64);
    EXPECT_EQ(boundary_edges(m), 0);
    EXPECT_GT(signed_volume(m), 0.95 * 4.0 / 3.0 * M_PI * 8.0);
    EXPECT_LT(signed_volume(m), 4.0 / 3.0 * M_PI * 8.0);
    EXPECT_NEAR(m.V.rowwise().norm().minCoeff(), 2.0, 1e-12);
}

TEST(Primitives, UvSphereClosedOutward) {
    const Mesh m = make_uv_sphere(1.5, 24, 12);
    EXPECT_EQ(m.V.rows(), 24 * 11 + 2);
    EXPECT_EQ(boundary_edges(m), 0);
    EXPECT_GT(signed_volume(m), 0.9 * 4.0 / 3.0 * M_PI * 1.5 * 1.5 * 1.5);
}

TEST(Primitives, CylinderOpenAndCapped) {
    const Mesh open = make_cylinder(1.0, 3.0, 16, 6, false);
    EXPECT_EQ(open.V.rows(), 16 * 7);
    EXPECT_EQ(boundary_edges(open), 32);
    const Mesh capped = make_cylinder(1.0, 3.0, 16, 6, true, 3);
    EXPECT_EQ(boundary_edges(capped), 0);
    EXPECT_GT(signed_volume(capped), 0.9 * M_PI * 3.0);
    EXPECT_NEAR(capped.V(capped.V.rows() - 2, 2), 0.0, 1e-15);
    EXPECT_NEAR(capped.V(capped.V.rows() - 1, 2), 3.0, 1e-15);
}

TEST(Primitives, TorusClosedOutward) {
    const Mesh m = make_torus(3.0, 1.0, 32, 16);
    EXPECT_EQ(boundary_edges(m), 0);
    EXPECT_GT(signed_volume(m), 0.9 * 2.0 * M_PI * M_PI * 3.0);
    EXPECT_NEAR(m.V(0, 0), 4.0, 1e-15); // vertex (0, 0) on the outer equator
}

TEST(Primitives, PlanePatchUpwardWithJitterInside) {
    const Mesh m = make_plane_patch(2.0, 1.0, 8, 4, 0.3, 3);
    EXPECT_EQ(m.V.rows(), 9 * 5);
    EXPECT_EQ(m.F.rows(), 64);
    EXPECT_EQ(boundary_edges(m), 24);
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
        const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)),
                              c = m.V.row(m.F(f, 2));
        EXPECT_GT((b - a).cross(c - a).z(), 0.0);
    }
}

TEST(Primitives, BentTubeClosedOutwardWithCapCentresLast) {
    const Mesh m = make_bent_tube(0.5, 3.0, 2.0, M_PI / 2, 16, true, 3);
    EXPECT_EQ(boundary_edges(m), 0);
    EXPECT_GT(signed_volume(m), 0.0);
    EXPECT_LT((Eigen::Vector3d(m.V.row(m.V.rows() - 2)) - Eigen::Vector3d(-3, 0, 0)).norm(), 1e-12);
    EXPECT_LT((Eigen::Vector3d(m.V.row(m.V.rows() - 1)) - Eigen::Vector3d(2, 5, 0)).norm(), 1e-9);
    const Mesh open = make_bent_tube(0.5, 3.0, 2.0, M_PI / 2, 16, false);
    EXPECT_EQ(boundary_edges(open), 32);
}

TEST(Primitives, RejectBadSizes) {
    EXPECT_THROW(make_icosphere(-1.0, 2), InvalidInput);
    EXPECT_THROW(make_cylinder(1.0, 1.0, 2, 1, false), InvalidInput);
    EXPECT_THROW(make_torus(1.0, 2.0, 8, 8), InvalidInput);
    EXPECT_THROW(make_plane_patch(1.0, 1.0, 0, 1), InvalidInput);
    EXPECT_THROW(make_bent_tube(1.0, 1.0, 0.5, 1.0, 8, true), InvalidInput);
}

} // namespace
} // namespace ramus::geometry
