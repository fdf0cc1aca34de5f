// Rusinkiewicz curvature on analytic surfaces: sphere, cylinder (with the minimal direction along
// the axis, per vertex and per face), torus (outer and inner equator).
#include "geometry/curvature/curvature.h"
#include "geometry/error.h"
#include "geometry/shapes/primitives.h"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

namespace ramus::geometry {
namespace {

TEST(Curvature, SphereIsUmbilicWithOneOverRadius) {
    const double r = 2.5;
    const Mesh m = make_icosphere(r, 4);
    const Curvature c = compute_curvature(m.V, m.F);
    double worst = 0.0;
    for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
        worst = std::max({worst, std::abs(c.k_min[v] * r - 1.0), std::abs(c.k_max[v] * r - 1.0)});
        EXPECT_NEAR(c.normals.row(v).dot(m.V.row(v).normalized()), 1.0, 1e-6);
    }
    std::printf("[curvature] icosphere s4: max |κr − 1| = %.4f\n", worst);
    EXPECT_LT(worst, 0.02);
    EXPECT_NEAR(c.mean.mean() * r, 1.0, 0.005);
}

TEST(Curvature, CylinderMinimalDirectionFollowsTheAxis) {
    const double r = 1.5;
    const Mesh m = make_cylinder(r, 10.0, 48, 60, false);
    const Curvature c = compute_curvature(m.V, m.F);
    double worst_kmin = 0.0, worst_kmax = 0.0, worst_angle = 0.0;
    for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
        if (m.V(v, 2) < 0.5 || m.V(v, 2) > 9.5) {
            continue; // one-sided estimates at the boundary loops
        }
        worst_kmin = std::max(worst_kmin, std::abs(c.k_min[v]) * r);
        worst_kmax = std::max(worst_kmax, std::abs(c.k_max[v] * r - 1.0));
        worst_angle = std::max(worst_angle, std::acos(std::min(1.0, std::abs(c.dir_min(v, 2)))));
    }
    std::printf("[curvature] cylinder: max |κmin·r| %.4f, max |κmax·r − 1| %.4f, max axis angle "
                "%.3f°\n",
                worst_kmin, worst_kmax, worst_angle * 180.0 / M_PI);
    EXPECT_LT(worst_kmin, 0.02);
    EXPECT_LT(worst_kmax, 0.02);
    EXPECT_LT(worst_angle * 180.0 / M_PI, 2.0);
    const Eigen::MatrixX3d C = face_min_curvature_direction(m.V, m.F, c);
    double worst_face = 0.0;
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
        EXPECT_NEAR(C.row(f).norm(), 1.0, 1e-9);
        const double z = m.V(m.F(f, 0), 2);
        if (z > 0.5 && z < 9.5) {
            worst_face = std::max(worst_face, std::acos(std::min(1.0, std::abs(C(f, 2)))));
        }
    }
    std::printf("[curvature] cylinder faces: max C axis angle %.3f°\n", worst_face * 180.0 / M_PI);
    EXPECT_LT(worst_face * 180.0 / M_PI, 2.0);
}

TEST(Curvature, JitteredCylinderWithinFewPercentAndDegrees) {
    // Vertices moved along the surface (angle and height) by up to 30% of the spacing: irregular
    // triangles, still exactly on the cylinder.
    const double r = 1.0;
    const int segments = 48;
    Mesh m = make_cylinder(r, 8.0, segments, 60, false);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-0.3, 0.3);
    const double dth = 2.0 * M_PI / segments, dz = 8.0 / 60;
    for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
        const double th = std::atan2(m.V(v, 1), m.V(v, 0)) + u(rng) * dth;
        m.V.row(v) = Eigen::RowVector3d(
            r * std::cos(th), r * std::sin(th),
            m.V(v, 2) + (v >= segments && v < m.V.rows() - segments ? u(rng) * dz : 0.0));
    }
    const Curvature c = compute_curvature(m.V, m.F);
    const Eigen::MatrixX3d C = face_min_curvature_direction(m.V, m.F, c);
    double mean_kmin = 0.0, mean_kmax = 0.0, mean_angle = 0.0, worst_angle = 0.0;
    int count = 0;
    for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
        if (m.V(v, 2) > 0.5 && m.V(v, 2) < 7.5) {
            mean_kmin += std::abs(c.k_min[v]) * r;
            mean_kmax += std::abs(c.k_max[v] * r - 1.0);
            ++count;
        }
    }
    int faces = 0, over5 = 0;
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
        if (m.V(m.F(f, 0), 2) > 0.5 && m.V(m.F(f, 0), 2) < 7.5) {
            const double a = std::acos(std::min(1.0, std::abs(C(f, 2)))) * 180.0 / M_PI;
            mean_angle += a;
            worst_angle = std::max(worst_angle, a);
            over5 += a > 5.0 ? 1 : 0;
            ++faces;
        }
    }
    mean_kmin /= count;
    mean_kmax /= count;
    mean_angle /= faces;
    std::printf("[curvature] jittered cylinder: mean |κmin·r| %.4f, mean |κmax·r − 1| %.4f, face "
                "C axis angle mean %.2f° max %.2f°, %d of %d faces over 5°\n",
                mean_kmin, mean_kmax, mean_angle, worst_angle, over5, faces);
    EXPECT_LT(mean_kmin, 0.05);
    EXPECT_LT(mean_kmax, 0.05);
    EXPECT_LT(mean_angle, 3.0);
    EXPECT_LT(over5, faces / 100); // isolated outliers on sliver triangles; Z smooths them
}

TEST(Curvature, CylinderOnIrregularBentTubeStillFindsTheAxisOnTheLegs) {
    const Mesh m = make_bent_tube(0.5, 4.0, 2.0, M_PI / 2, 32, false);
    const Curvature c = compute_curvature(m.V, m.F);
    const Eigen::MatrixX3d C = face_min_curvature_direction(m.V, m.F, c);
    double worst = 0.0;
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
        const double x = m.V(m.F(f, 0), 0);
        if (x < -0.5 && x > -3.5) { // the first straight leg runs along x
            worst = std::max(worst, std::acos(std::min(1.0, std::abs(C(f, 0)))));
        }
    }
    EXPECT_LT(worst * 180.0 / M_PI, 3.0);
}

TEST(Curvature, TorusEquators) {
    const double R = 3.0, r = 1.0;
    const int nu = 160, nv = 48;
    const Mesh m = make_torus(R, r, nu, nv);
    const Curvature c = compute_curvature(m.V, m.F);
    // Outer equator (j = 0): κ = 1/(R + r) along the major circle, 1/r around the tube.
    // Inner equator (j = nv/2): κ = −1/(R − r) along, 1/r around.
    double worst_outer = 0.0, worst_inner = 0.0;
    for (int i = 0; i < nu; ++i) {
        const int o = i * nv, in = i * nv + nv / 2;
        worst_outer = std::max({worst_outer, std::abs(c.k_min[o] - 1.0 / (R + r)) * (R + r),
                                std::abs(c.k_max[o] - 1.0 / r) * r});
        worst_inner = std::max({worst_inner, std::abs(c.k_min[in] + 1.0 / (R - r)) * (R - r),
                                std::abs(c.k_max[in] - 1.0 / r) * r});
        EXPECT_LT(std::abs(c.dir_min(o, 2)), 0.02); // along the major circle (horizontal)
    }
    std::printf("[curvature] torus: max rel. error outer %.4f, inner %.4f\n", worst_outer,
                worst_inner);
    EXPECT_LT(worst_outer, 0.03);
    EXPECT_LT(worst_inner, 0.03);
}

TEST(Curvature, RejectsEmptyAndBadIndices) {
    EXPECT_THROW(compute_curvature(Eigen::MatrixX3d(0, 3), Eigen::MatrixX3i(0, 3)), InvalidInput);
    Mesh m = make_icosphere(1.0, 1);
    m.F(2, 2) = 1000;
    EXPECT_THROW(compute_curvature(m.V, m.F), InvalidInput);
}

} // namespace
} // namespace ramus::geometry
