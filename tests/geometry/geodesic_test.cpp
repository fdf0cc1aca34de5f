// Heat-method geodesics against closed-form distances: plane (Euclidean), sphere (great circle),
// open and capped cylinder (unrolled), with the error falling under refinement (the intrinsic
// Delaunay triangulation on needle meshes: intrinsic_delaunay_test.cpp; exact polyhedral
// geodesics on real meshes: geodesic_reference_test.cpp).
#include "geometry/error.h"
#include "geometry/geodesic/heat_geodesic.h"
#include "geometry/operators/gradient.h"
#include "geometry/shapes/primitives.h"

#include <Eigen/Geometry>
#include <cmath>
#include <gtest/gtest.h>
#include <vector>

namespace ramus::geometry {
namespace {

// Mean of |G − exact| / exact over vertices with exact > min_distance and mask true.
template <class Mask>
double mean_relative_error(const Eigen::VectorXd& G, const Eigen::VectorXd& exact,
                           double min_distance, Mask mask) {
    double sum = 0.0;
    int count = 0;
    for (Eigen::Index i = 0; i < G.size(); ++i) {
        if (exact[i] > min_distance && mask(i)) {
            sum += std::abs(G[i] - exact[i]) / exact[i];
            ++count;
        }
    }
    EXPECT_GT(count, 0);
    return sum / std::max(count, 1);
}

double plane_error(int n, HeatBoundary boundary) {
    const Mesh m = make_plane_patch(2.0, 2.0, n, n, 0.25, 7);
    const int source = (n / 2) * (n + 1) + n / 2; // the centre vertex
    HeatGeodesicOptions opt;
    opt.boundary = boundary;
    const Eigen::VectorXd G = HeatGeodesicSolver(m.V, m.F, opt).distance(source);
    EXPECT_EQ(G[source], 0.0);
    Eigen::VectorXd exact(m.V.rows());
    for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
        exact[i] = (m.V.row(i) - m.V.row(source)).norm();
    }
    return mean_relative_error(G, exact, 2.0 / n * 1.5, [](Eigen::Index) { return true; });
}

TEST(HeatGeodesic, PlanePatchIsEuclideanAndConverges) {
    const double e16 = plane_error(16, HeatBoundary::average);
    const double e32 = plane_error(32, HeatBoundary::average);
    const double e64 = plane_error(64, HeatBoundary::average);
    std::printf("[geodesic] plane (jittered) mean rel. error: 16² %.4f, 32² %.4f, 64² %.4f\n", e16,
                e32, e64);
    EXPECT_LT(e64, 0.02);
    EXPECT_LT(e32, e16);
    EXPECT_LT(e64, e32);
    // Averaging Neumann and Dirichlet beats Neumann alone near the boundary.
    const double neumann = plane_error(32, HeatBoundary::neumann);
    std::printf("[geodesic] plane 32² Neumann only %.4f\n", neumann);
    EXPECT_LT(e32, neumann);
}

double sphere_error(int subdivisions) {
    const double r = 3.0;
    const Mesh m = make_icosphere(r, subdivisions);
    const Eigen::VectorXd G = heat_geodesic(m, 0);
    Eigen::VectorXd exact(m.V.rows());
    const Eigen::Vector3d s = m.V.row(0).normalized();
    for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
        exact[i] = r * std::acos(std::clamp(s.dot(m.V.row(i).normalized()), -1.0, 1.0));
    }
    return mean_relative_error(G, exact, 0.05 * r, [](Eigen::Index) { return true; });
}

TEST(HeatGeodesic, SphereGreatCircleAndConverges) {
    const double e3 = sphere_error(3), e4 = sphere_error(4), e5 = sphere_error(5);
    std::printf("[geodesic] icosphere mean rel. error: s3 %.4f, s4 %.4f, s5 %.4f\n", e3, e4, e5);
    EXPECT_LT(e5, 0.01);
    EXPECT_LT(e4, e3);
    EXPECT_LT(e5, e4);
}

// Cylinder r = 1, height 8; source on the side at mid-height. The unrolled distance is exact
// for side vertices whose geodesic cannot shortcut over a cap (capped) or reach the boundary.
double cylinder_error(int segments, bool capped) {
    const double r = 1.0, height = 8.0;
    const double ds = 2.0 * M_PI * r / segments;
    const int stacks = static_cast<int>(std::lround(height / ds));
    const Mesh m = make_cylinder(r, height, segments, stacks, capped, capped ? segments / 6 : 1);
    const int source = (stacks / 2) * segments; // angle 0, z = height/2
    const double zs = m.V(source, 2);
    const Eigen::VectorXd G = heat_geodesic(m, source);
    const Eigen::Index side = static_cast<Eigen::Index>(stacks + 1) * segments;
    Eigen::VectorXd exact = Eigen::VectorXd::Zero(m.V.rows());
    for (Eigen::Index i = 0; i < side; ++i) {
        double dth = std::abs(std::atan2(m.V(i, 1), m.V(i, 0)));
        exact[i] = std::hypot(r * dth, m.V(i, 2) - zs);
    }
    return mean_relative_error(G, exact, 3.0 * ds, [&](Eigen::Index i) {
        if (i >= side) {
            return false;
        }
        const double z = m.V(i, 2);
        // Any path through a cap is at least as long as going to the rim and back; stay a band
        // away from the open boundary too (the heat method's boundary error).
        return exact[i] <= std::min(zs + z, 2.0 * height - zs - z) && z > 1.0 && z < height - 1.0;
    });
}

TEST(HeatGeodesic, OpenAndCappedCylinderUnrolledDistanceAndConverges) {
    const double o16 = cylinder_error(16, false), o32 = cylinder_error(32, false),
                 o64 = cylinder_error(64, false);
    const double c16 = cylinder_error(16, true), c32 = cylinder_error(32, true),
                 c64 = cylinder_error(64, true);
    std::printf("[geodesic] cylinder open: 16 %.4f, 32 %.4f, 64 %.4f; capped: 16 %.4f, 32 %.4f, "
                "64 %.4f\n",
                o16, o32, o64, c16, c32, c64);
    EXPECT_LT(o64, 0.02);
    EXPECT_LT(c64, 0.02);
    EXPECT_LT(o32, o16);
    EXPECT_LT(o64, o32);
    EXPECT_LT(c32, c16);
    EXPECT_LT(c64, c32);
}

TEST(HeatGeodesic, ContinuesPastHeatUnderflowOnALongTube) {
    // An open tube 2,000 edges long, source on the bottom rim: one heat pass (t = h²) underflows
    // some 1,360 edges out (kHeatPeak); the continuation passes must keep G = the unrolled
    // distance to the far end (without them G went flat there).
    const double r = 0.05;
    const int segments = 12, stacks = 2000;
    const double height = stacks * (2.0 * M_PI * r / segments);
    const Mesh m = make_cylinder(r, height, segments, stacks, false);
    const HeatGeodesicSolver solver(m.V, m.F);
    const Eigen::VectorXd G = solver.distance(0);
    EXPECT_GE(solver.last_solve_timings().passes, 2);
    double worst = 0.0;
    for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
        const double dth = std::abs(std::atan2(m.V(i, 1), m.V(i, 0)));
        const double exact = std::hypot(r * dth, m.V(i, 2) - m.V(0, 2));
        if (exact > 0.1 * height) {
            worst = std::max(worst, std::abs(G[i] - exact) / exact);
        }
    }
    // No kink where one pass hands over to the next: G's rise from ring to ring along the line
    // through the source (angle 0: the exact rise is the ring spacing) stays the spacing. Passes
    // that restarted from an isoline of G with its level as the offset rose 11% short there
    // (58% from the rim as a set).
    const auto worst_ring_step = [&](const Eigen::VectorXd& g) {
        double step_error = 0.0;
        for (int s = stacks / 10; s < stacks; ++s) {
            const double exact = m.V((s + 1) * segments, 2) - m.V(s * segments, 2);
            step_error = std::max(
                step_error, std::abs(g[(s + 1) * segments] - g[s * segments] - exact) / exact);
        }
        return step_error;
    };
    const double step = worst_ring_step(G);
    std::printf("[geodesic] long tube (%d edges): %d passes, worst relative error %.4f, worst "
                "ring-to-ring rise error %.4f\n",
                stacks, solver.last_solve_timings().passes, worst, step);
    EXPECT_LT(worst, 0.02);
    EXPECT_LT(step, 0.01);
    // The whole bottom rim as the source set, as parameterize's detected root loop (deferred,
    // one solve): the continuation solves φ on the rim's Dirichlet factor once it is far from the
    // rim (kFarFromZeroSet) instead of factorizing the Neumann matrix; G = height above the rim.
    {
        std::vector<int> rim;
        for (int v = 0; v < segments; ++v) {
            rim.push_back(v);
        }
        HeatGeodesicOptions as_param;
        as_param.defer_source_factorizations = true;
        as_param.keep_heat_factorization = false;
        as_param.source_set = rim;
        const HeatGeodesicSolver set_solver(m.V, m.F, as_param);
        const Eigen::VectorXd Gs = set_solver.distance(rim, true);
        EXPECT_GE(set_solver.last_solve_timings().passes, 2);
        double set_worst = 0.0;
        for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
            const double exact = m.V(i, 2) - m.V(0, 2);
            if (exact > 0.1 * height) {
                set_worst = std::max(set_worst, std::abs(Gs[i] - exact) / exact);
            }
        }
        const double set_step = worst_ring_step(Gs);
        std::printf("[geodesic] long tube from its rim as a set: %d passes, worst relative error "
                    "%.4f, worst ring-to-ring rise error %.4f\n",
                    set_solver.last_solve_timings().passes, set_worst, set_step);
        EXPECT_LT(set_worst, 0.02);
        EXPECT_LT(set_step, 0.01);
        for (const int v : rim) {
            EXPECT_EQ(Gs[v], 0.0);
        }
    }
    // From the middle of a longer open tube (2,000 edges each way): the first pass averages the
    // Neumann and Dirichlet heat, the continuation passes start from interior isolines and use
    // the Neumann heat alone; G stays the unrolled distance both ways.
    {
        const int long_stacks = 4000;
        const double long_height = long_stacks * (2.0 * M_PI * r / segments);
        const Mesh tube = make_cylinder(r, long_height, segments, long_stacks, false);
        const int mid = segments * (long_stacks / 2);
        const HeatGeodesicSolver mid_solver(tube.V, tube.F);
        ASSERT_FALSE(mid_solver.boundary_vertices()[mid]);
        const Eigen::VectorXd Gm = mid_solver.distance(mid);
        EXPECT_GE(mid_solver.last_solve_timings().passes, 2);
        const double a0 = std::atan2(tube.V(mid, 1), tube.V(mid, 0));
        double mid_worst = 0.0;
        for (Eigen::Index i = 0; i < tube.V.rows(); ++i) {
            const double dth =
                std::remainder(std::atan2(tube.V(i, 1), tube.V(i, 0)) - a0, 2.0 * M_PI);
            const double exact = std::hypot(r * dth, tube.V(i, 2) - tube.V(mid, 2));
            if (exact > 0.05 * long_height) {
                mid_worst = std::max(mid_worst, std::abs(Gm[i] - exact) / exact);
            }
        }
        std::printf("[geodesic] long tube from its middle (%d edges each way): %d passes, worst "
                    "relative error %.4f\n",
                    long_stacks / 2, mid_solver.last_solve_timings().passes, mid_worst);
        EXPECT_LT(mid_worst, 0.02);
    }
    // Dirichlet-only heat continues from interior vertices only (it cannot start on the rim).
    HeatGeodesicOptions dirichlet;
    dirichlet.boundary = HeatBoundary::dirichlet;
    const Eigen::VectorXd Gd = HeatGeodesicSolver(m.V, m.F, dirichlet).distance(segments * 5);
    EXPECT_GT(Gd.maxCoeff(), 0.9 * height);
    // A short tube needs one pass, and the continuation changes nothing there.
    const Mesh short_tube = make_cylinder(r, 1.0, segments, 50, false);
    const HeatGeodesicSolver short_solver(short_tube.V, short_tube.F);
    (void)short_solver.distance(0);
    EXPECT_EQ(short_solver.last_solve_timings().passes, 1);
}

// A source set's distance is 0 on all of it (Dirichlet φ), U's potential with a zero set is 0
// there; the constructor's source-set hint (factorize the set's variants up front, the Neumann
// Poisson matrix on first use) changes no value.
TEST(HeatGeodesic, SourceSetIsZeroAndTheHintChangesNothing) {
    const Mesh m = make_bent_tube(0.5, 3.0, 1.5, M_PI / 2, 24, false, 4);
    std::vector<int> ring; // the first open ring: a boundary loop
    for (int v = 0; v < 24; ++v) {
        ring.push_back(v);
    }
    HeatGeodesicOptions hinted;
    hinted.source_set = ring;
    const HeatGeodesicSolver plain(m.V, m.F), with_hint(m.V, m.F, hinted);
    const Eigen::VectorXd a = plain.distance(ring, true), b = with_hint.distance(ring, true);
    for (const int v : ring) {
        EXPECT_EQ(a[v], 0.0);
    }
    EXPECT_GT(a.minCoeff(), -1e-12);
    EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-12 * a.maxCoeff());
    Eigen::MatrixX3d Z = face_gradient_from_basis(plain.gradient_basis(), m.F, a);
    const std::vector<char> active(static_cast<size_t>(m.F.rows()), 1);
    const Eigen::VectorXd u = plain.solve_potential(Z, active, ring);
    const Eigen::VectorXd w = with_hint.solve_potential(Z, active, ring);
    for (const int v : ring) {
        EXPECT_EQ(u[v], 0.0);
    }
    // The potential of ∇G with G's own zero set is G.
    EXPECT_LT((u - a).cwiseAbs().maxCoeff(), 1e-6 * a.maxCoeff());
    EXPECT_LT((u - w).cwiseAbs().maxCoeff(), 1e-12 * a.maxCoeff());
    // A vertex source afterwards: the deferred Neumann factorization.
    const Eigen::VectorXd c = plain.distance(100), d = with_hint.distance(100);
    EXPECT_LT((c - d).cwiseAbs().maxCoeff(), 1e-12 * c.maxCoeff());
    EXPECT_THROW((void)plain.solve_potential(Z, active, {int(m.V.rows())}), InvalidInput);
}

// Deferring the source's factorizations (the root still unknown) and releasing the heat
// factorization after one solve change no value; a released solver refuses a second solve, also
// after a solve that needed continuation passes (all its heat passes come before φ).
TEST(HeatGeodesic, DeferredAndOneSolveFactorizationsChangeNothing) {
    const Mesh m = make_bent_tube(0.5, 3.0, 1.5, M_PI / 2, 24, false, 4);
    std::vector<int> ring;
    for (int v = 0; v < 24; ++v) {
        ring.push_back(v);
    }
    HeatGeodesicOptions deferred;
    deferred.defer_source_factorizations = true;
    HeatGeodesicOptions once = deferred;
    once.keep_heat_factorization = false;
    const HeatGeodesicSolver plain(m.V, m.F), later(m.V, m.F, deferred);
    for (const bool set : {true, false}) {
        const HeatGeodesicSolver one(m.V, m.F, once);
        const Eigen::VectorXd a = set ? plain.distance(ring, true) : plain.distance(100);
        const Eigen::VectorXd b = set ? later.distance(ring, true) : later.distance(100);
        const Eigen::VectorXd c = set ? one.distance(ring, true) : one.distance(100);
        EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-12 * a.maxCoeff());
        EXPECT_LT((a - c).cwiseAbs().maxCoeff(), 1e-12 * a.maxCoeff());
        EXPECT_THROW((void)one.distance(5), SolverError);
    }
    // Continuation passes (heat underflow on a long tube): the same values, and the heat
    // factorization is gone afterwards all the same.
    const Mesh tube = make_cylinder(0.05, 2000 * (2.0 * M_PI * 0.05 / 12), 12, 2000, false);
    const HeatGeodesicSolver long_once(tube.V, tube.F, once);
    const Eigen::VectorXd g = long_once.distance(0);
    EXPECT_GE(long_once.last_solve_timings().passes, 2);
    EXPECT_LT((g - HeatGeodesicSolver(tube.V, tube.F).distance(0)).cwiseAbs().maxCoeff(),
              1e-12 * g.maxCoeff());
    EXPECT_THROW((void)long_once.distance(5), SolverError);
}

TEST(HeatGeodesic, NewSourceReusesFactorizationAndMatchesOneShot) {
    const Mesh m = make_torus(3.0, 1.0, 48, 16);
    const HeatGeodesicSolver solver(m.V, m.F);
    const Eigen::VectorXd a = solver.distance(5);
    const Eigen::VectorXd b = solver.distance(300);
    EXPECT_LT((b - heat_geodesic(m, 300)).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_EQ(a[5], 0.0);
    EXPECT_EQ(b[300], 0.0);
    EXPECT_GT(a.minCoeff(), -1e-9);
    // Symmetry of distance: G_a(300) ≈ G_b(5).
    EXPECT_NEAR(a[300], b[5], 0.02 * a[300]);
}

TEST(HeatGeodesic, IntrinsicDelaunayChangesNothingOnADelaunayMesh) {
    // A torus of near-square cells and a regular grid are already Delaunay: no flip, and G with
    // the intrinsic triangulation is G without it, to the bit.
    for (const Mesh& m : {make_torus(3.0, 1.0, 24, 64), make_plane_patch(2.0, 2.0, 12, 12)}) {
        HeatGeodesicOptions input, intrinsic;
        input.intrinsic_delaunay = false;
        intrinsic.intrinsic_delaunay = true;
        const HeatGeodesicSolver with(m.V, m.F, intrinsic), without(m.V, m.F, input);
        EXPECT_EQ(with.setup_timings().flips, 0);
        EXPECT_EQ(with.time_step(), without.time_step());
        EXPECT_EQ(with.distance(7), without.distance(7));
    }
}

TEST(HeatGeodesic, OtherComponentsAreInfinite) {
    Mesh a = make_icosphere(1.0, 2), b = make_icosphere(1.0, 2);
    Mesh m;
    m.V.resize(a.V.rows() * 2, 3);
    m.V << a.V, (b.V.rowwise() + Eigen::RowVector3d(5, 0, 0));
    m.F.resize(a.F.rows() * 2, 3);
    m.F << a.F, (b.F.array() + static_cast<int>(a.V.rows())).matrix();
    const Eigen::VectorXd G = heat_geodesic(m, 0);
    EXPECT_TRUE(G.head(a.V.rows()).allFinite());
    EXPECT_TRUE(std::isinf(G[a.V.rows() + 3]));
}

TEST(HeatGeodesic, RejectsBadInput) {
    const Mesh m = make_icosphere(1.0, 1);
    const HeatGeodesicSolver solver(m.V, m.F);
    EXPECT_THROW((void)solver.distance(-1), InvalidInput);
    EXPECT_THROW((void)solver.distance(static_cast<int>(m.V.rows())), InvalidInput);
    Mesh bad = m;
    bad.V(3, 1) = std::nan("");
    EXPECT_THROW(HeatGeodesicSolver(bad.V, bad.F), InvalidInput);
    Mesh extra = m;
    extra.V.conservativeResize(m.V.rows() + 1, 3);
    extra.V.bottomRows(1).setZero();
    EXPECT_THROW(HeatGeodesicSolver(extra.V, extra.F), InvalidInput);
    EXPECT_THROW(HeatGeodesicSolver(Eigen::MatrixX3d(0, 3), Eigen::MatrixX3i(0, 3)), InvalidInput);
    HeatGeodesicOptions bad_fraction;
    bad_fraction.intrinsic_poisson_fraction = -0.5;
    EXPECT_THROW(HeatGeodesicSolver(m.V, m.F, bad_fraction), InvalidInput);
    bad_fraction.intrinsic_poisson_fraction = std::nan("");
    EXPECT_THROW(HeatGeodesicSolver(m.V, m.F, bad_fraction), InvalidInput);
}

} // namespace
} // namespace ramus::geometry
