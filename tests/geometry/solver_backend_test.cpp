// The sparse factorization backends (geometry/geodesic/shared_pattern_ldlt.h) agree: Eigen's
// simplicial LDLᵀ and CHOLMOD's supernodal LLᵀ give the same G and U on closed and open meshes;
// AMD's fill count equals the entries of Eigen's factor; threads change nothing.
#include "geometry/error.h"
#include "geometry/geodesic/heat_geodesic.h"
#include "geometry/geodesic/shared_pattern_ldlt.h"
#include "geometry/operators/cotan_laplacian.h"
#include "geometry/param/u_coordinate.h"
#include "geometry/shapes/primitives.h"
#include "tests/support/factor_count.h"

#include <cmath>
#include <gtest/gtest.h>
#include <memory>

namespace ramus::geometry {
namespace {

// max |a − b| / max |a| over finite entries.
double relative_difference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    EXPECT_EQ(a.size(), b.size());
    double diff = 0.0, scale = 0.0;
    for (Eigen::Index i = 0; i < a.size(); ++i) {
        if (std::isfinite(a[i])) {
            diff = std::max(diff, std::abs(a[i] - b[i]));
            scale = std::max(scale, std::abs(a[i]));
        }
    }
    return diff / scale;
}

Eigen::VectorXd distance_with(const Mesh& m, LdltBackend backend, int source) {
    HeatGeodesicOptions opt;
    opt.backend = backend;
    const HeatGeodesicSolver solver(m.V, m.F, opt);
    EXPECT_EQ(solver.setup_timings().backend, backend);
    return solver.distance(source);
}

TEST(SolverBackend, SimplicialAndSupernodalGiveTheSameGeodesics) {
    const Mesh closed = make_torus(3.0, 1.0, 60, 24);
    const Mesh open = make_cylinder(1.0, 4.0, 32, 24, false); // boundary: Neumann + Dirichlet
    for (const Mesh* m : {&closed, &open}) {
        const Eigen::VectorXd a = distance_with(*m, LdltBackend::simplicial, 5);
        const Eigen::VectorXd b = distance_with(*m, LdltBackend::supernodal, 5);
        EXPECT_GT(a.maxCoeff(), 1.0);
        EXPECT_LT(relative_difference(a, b), 1e-8);
    }
}

TEST(SolverBackend, SimplicialAndSupernodalGiveTheSameU) {
    const Mesh m = make_bent_tube(0.5, 3.0, 2.0, 1.5, 24, true);
    UOptions a, b;
    a.heat.backend = LdltBackend::simplicial;
    b.heat.backend = LdltBackend::supernodal;
    const UResult ra = compute_u(m, 0, a);
    const UResult rb = compute_u(m, 0, b);
    EXPECT_LT(relative_difference(ra.G, rb.G), 1e-8);
    EXPECT_LT(relative_difference(ra.U, rb.U), 1e-8);
}

TEST(SolverBackend, FillCountMatchesEigensFactor) {
    const Mesh m = make_torus(3.0, 1.0, 40, 16);
    const Eigen::SparseMatrix<double> L = cotan_laplacian(m.V, m.F);
    const SharedPatternOrdering ordering(L, LdltBackend::automatic);
    // Eigen's simplicial factor of the same permuted pattern stores exactly these entries.
    EXPECT_EQ(ordering.factor_nonzeros(),
              test::simplicial_factor_nonzeros(ordering.permuted_upper()));
    EXPECT_GT(ordering.factor_flops(), ordering.factor_nonzeros());
}

TEST(SolverBackend, ThreeColumnSolveMatchesSingleSolves) {
    // Large enough (> 20k rows) for the simplicial path's threads.
    const Mesh m = make_torus(3.0, 1.0, 200, 110);
    Eigen::SparseMatrix<double> A = cotan_laplacian(m.V, m.F);
    A *= -1.0;
    for (Eigen::Index i = 0; i < A.rows(); ++i) {
        A.coeffRef(i, i) += 0.01; // −L + εI: positive definite, L's pattern
    }
    const Eigen::MatrixX3d B = Eigen::MatrixX3d::Random(A.rows(), 3);
    for (LdltBackend backend : {LdltBackend::simplicial, LdltBackend::supernodal}) {
        const auto ordering = std::make_shared<const SharedPatternOrdering>(A, backend, &m.V);
        SharedPatternLdlt ldlt(ordering);
        ldlt.factorize(A.valuePtr());
        Eigen::MatrixX3d X;
        ldlt.solve(B, X);
        for (int c = 0; c < 3; ++c) {
            const Eigen::VectorXd x = ldlt.solve(Eigen::VectorXd(B.col(c)));
            EXPECT_LT((X.col(c) - x).cwiseAbs().maxCoeff(), 1e-12 * x.cwiseAbs().maxCoeff());
        }
        EXPECT_LT((A * X - B).cwiseAbs().maxCoeff(), 1e-9);
    }
}

TEST(SolverBackend, ParseAndName) {
    for (LdltBackend b :
         {LdltBackend::automatic, LdltBackend::simplicial, LdltBackend::supernodal}) {
        EXPECT_EQ(parse_ldlt_backend(to_string(b)), b);
    }
    EXPECT_THROW((void)parse_ldlt_backend("dense"), InvalidInput);
}

TEST(SolverBackend, ThreadsDoNotChangeTheResult) {
    const Mesh m = make_torus(3.0, 1.0, 120, 48); // > 4096 vertices: smoothing splits in two
    UOptions serial, parallel;
    serial.parallel = false;
    const UResult a = compute_u(m, 7, serial);
    const UResult b = compute_u(m, 7, parallel);
    EXPECT_EQ(a.G, b.G);
    EXPECT_EQ(a.U, b.U);
    EXPECT_EQ(a.Z, b.Z);
}

TEST(SolverBackend, SupernodalRejectsAnIndefiniteMatrix) {
    Eigen::SparseMatrix<double> A(3, 3);
    A.insert(0, 0) = 1.0;
    A.insert(1, 1) = -1.0;
    A.insert(2, 2) = 1.0;
    A.makeCompressed();
    const auto ordering = std::make_shared<const SharedPatternOrdering>(A, LdltBackend::supernodal);
    SharedPatternLdlt ldlt(ordering);
    const double values[3] = {1.0, -1.0, 1.0};
    EXPECT_THROW(ldlt.factorize(values), SolverError);
}

} // namespace
} // namespace ramus::geometry
