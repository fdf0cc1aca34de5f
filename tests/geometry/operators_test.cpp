// Discrete operators: Laplacian invariants, gradient exactness, divergence/gradient adjointness.
#include "geometry/error.h"
#include "geometry/operators/cotan_laplacian.h"
#include "geometry/operators/divergence.h"
#include "geometry/operators/gradient.h"
#include "geometry/operators/mass_matrix.h"
#include "geometry/shapes/primitives.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <random>

namespace ramus::geometry {
namespace {

// A closed irregular mesh: an icosphere with random radial and tangential noise.
Mesh random_closed_mesh(std::uint32_t seed) {
    Mesh m = make_icosphere(2.0, 3);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-0.08, 0.08);
    for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
        m.V.row(i) += Eigen::RowVector3d(u(rng), u(rng), u(rng));
    }
    return m;
}

std::vector<Mesh> test_meshes() {
    return {random_closed_mesh(1),
            random_closed_mesh(2),
            make_plane_patch(3.0, 2.0, 9, 7, 0.3, 5),
            make_cylinder(1.0, 3.0, 17, 9, false),
            make_torus(3.0, 1.0, 24, 12),
            make_bent_tube(0.5, 2.0, 1.5, 2.0, 12, true, 3)};
}

// Independent dense reference: ½(cot α + cot β) from angles (acos), no shared code with the
// assembler beyond the sign convention.
Eigen::MatrixXd dense_cotan_reference(const Mesh& m) {
    Eigen::MatrixXd L = Eigen::MatrixXd::Zero(m.V.rows(), m.V.rows());
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            const int c = m.F(f, k), i = m.F(f, (k + 1) % 3), j = m.F(f, (k + 2) % 3);
            const Eigen::Vector3d a = m.V.row(i) - m.V.row(c), b = m.V.row(j) - m.V.row(c);
            const double th = std::acos(a.normalized().dot(b.normalized()));
            const double w = 0.5 / std::tan(th);
            L(i, j) += w;
            L(j, i) += w;
            L(i, i) -= w;
            L(j, j) -= w;
        }
    }
    return L;
}

TEST(CotanLaplacian, RowsSumToZeroSymmetricNegativeSemidefinite) {
    for (const Mesh& m : test_meshes()) {
        const Eigen::SparseMatrix<double> L = cotan_laplacian(m.V, m.F);
        const Eigen::VectorXd ones = Eigen::VectorXd::Ones(m.V.rows());
        EXPECT_LT((L * ones).cwiseAbs().maxCoeff(), 1e-10);
        const Eigen::MatrixXd D = Eigen::MatrixXd(L);
        EXPECT_LT((D - D.transpose()).cwiseAbs().maxCoeff(), 1e-12);
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(D);
        EXPECT_LT(es.eigenvalues().maxCoeff(), 1e-9 * es.eigenvalues().cwiseAbs().maxCoeff());
        EXPECT_LT((D - dense_cotan_reference(m)).cwiseAbs().maxCoeff(), 1e-9);
    }
}

TEST(CotanLaplacian, AssemblerRefillMatchesFreshAssembly) {
    Mesh a = random_closed_mesh(3);
    CotanLaplacianAssembler assembler(a.F, a.V.rows());
    assembler.assemble(a.V);
    a.V *= 0.7;
    a.V.col(0) *= 1.3; // anisotropic: changes the cotangents
    const Eigen::SparseMatrix<double> fresh = cotan_laplacian(a.V, a.F);
    const Eigen::SparseMatrix<double>& refilled = assembler.assemble(a.V);
    EXPECT_LT((Eigen::MatrixXd(fresh) - Eigen::MatrixXd(refilled)).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_EQ(refilled.nonZeros(), fresh.nonZeros());
}

TEST(CotanLaplacian, LinearFunctionIsHarmonicInTheInteriorOfAPlane) {
    const Mesh m = make_plane_patch(2.0, 1.0, 12, 8, 0.3, 9);
    const Eigen::VectorXd u = 2.0 * m.V.col(0) - 3.0 * m.V.col(1);
    const Eigen::VectorXd Lu = cotan_laplacian(m.V, m.F) * u;
    for (int j = 1; j < 8; ++j) {
        for (int i = 1; i < 12; ++i) {
            EXPECT_NEAR(Lu[j * 13 + i], 0.0, 1e-10);
        }
    }
}

TEST(CotanLaplacian, NeedleTrianglesStayFiniteAndSemidefinite) {
    Mesh m = make_plane_patch(1.0, 1.0, 4, 4);
    m.V(6, 0) = m.V(7, 0) - 1e-14; // collapse an edge: zero-area triangles
    m.V(6, 1) = m.V(7, 1);
    const Eigen::MatrixXd D = Eigen::MatrixXd(cotan_laplacian(m.V, m.F));
    EXPECT_TRUE(D.allFinite());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(D);
    EXPECT_LT(es.eigenvalues().maxCoeff(), 1e-6 * es.eigenvalues().cwiseAbs().maxCoeff());
}

TEST(CotanLaplacian, RejectsOutOfRangeIndices) {
    Mesh m = make_plane_patch(1.0, 1.0, 2, 2);
    m.F(0, 1) = 100;
    EXPECT_THROW(cotan_laplacian(m.V, m.F), InvalidInput);
    m.F(0, 1) = -1;
    EXPECT_THROW(CotanLaplacianAssembler(m.F, m.V.rows()), InvalidInput);
}

TEST(MassMatrix, SumsToSurfaceArea) {
    const Mesh plane = make_plane_patch(3.0, 2.0, 7, 5, 0.3, 2);
    EXPECT_NEAR(lumped_mass(plane.V, plane.F).sum(), 6.0, 1e-12);
    const Mesh cyl = make_cylinder(1.0, 2.0, 64, 4, false);
    // Inscribed polygon: area = height · perimeter of the 64-gon.
    EXPECT_NEAR(lumped_mass(cyl.V, cyl.F).sum(), 2.0 * 64 * 2.0 * std::sin(M_PI / 64), 1e-10);
}

TEST(Gradient, ExactForLinearFunctionsOnEveryFace) {
    // On a plane any linear function is reproduced exactly; on a curved mesh the gradient of
    // the ambient linear function ⟨a, x⟩ is a's projection into each face's plane.
    for (const Mesh& m : test_meshes()) {
        const Eigen::Vector3d a(0.3, -1.2, 0.7);
        const Eigen::VectorXd u = m.V * a;
        const Eigen::MatrixX3d g = face_gradient(m.V, m.F, u);
        for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
            const Eigen::Vector3d n =
                (Eigen::Vector3d(m.V.row(m.F(f, 1)) - m.V.row(m.F(f, 0))))
                    .cross(Eigen::Vector3d(m.V.row(m.F(f, 2)) - m.V.row(m.F(f, 0))))
                    .normalized();
            const Eigen::Vector3d expect = a - a.dot(n) * n;
            EXPECT_LT((Eigen::Vector3d(g.row(f)) - expect).norm(), 1e-10);
        }
    }
}

TEST(Gradient, IntegralOfLinearGradientOverPlaneIsAreaTimesGradient) {
    const Mesh m = make_plane_patch(3.0, 2.0, 10, 6, 0.35, 4);
    const Eigen::VectorXd u = (4.0 * m.V.col(0) + 0.5 * m.V.col(1)).array() + 1.0;
    const Eigen::MatrixX3d g = face_gradient(m.V, m.F, u);
    const Eigen::VectorXd A = face_areas(m.V, m.F);
    const Eigen::RowVector3d integral = A.transpose() * g;
    EXPECT_LT((integral - Eigen::RowVector3d(24.0, 3.0, 0.0)).norm(), 1e-10);
    // Gauss: ∫∇u = ∮ u n ds along the boundary; on the rectangle's edges with u linear:
    // x-component = (u(3,·) − u(0,·)) integrated over y ∈ [0,2] = 12·2 = 24.
}

TEST(Gradient, SparseMatrixMatchesFunctionForm) {
    const Mesh m = random_closed_mesh(7);
    Eigen::VectorXd u = Eigen::VectorXd::Random(m.V.rows());
    const Eigen::VectorXd Gu = gradient_matrix(m.V, m.F) * u;
    const Eigen::MatrixX3d g = face_gradient(m.V, m.F, u);
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
        for (int d = 0; d < 3; ++d) {
            EXPECT_NEAR(Gu[3 * f + d], g(f, d), 1e-12);
        }
    }
}

// The solvers' compact basis (two single-precision rows per face): the full basis's gradients to
// single precision, the three rows summing to 0 (to rounding), a constant far from zero without
// any gradient at all.
TEST(Gradient, CompactBasisMatchesTheFullOneToSinglePrecision) {
    for (const Mesh& m : test_meshes()) {
        const CompactGradientBasis compact(m.V, m.F);
        ASSERT_EQ(compact.face_count(), m.F.rows());
        const Eigen::MatrixX3d full = gradient_basis(m.V, m.F);
        for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
            const double scale = full.middleRows<3>(3 * f).norm();
            for (int c = 0; c < 3; ++c) {
                EXPECT_LE((compact(f, c) - full.row(3 * f + c)).norm(), 2e-7 * scale);
            }
            EXPECT_LE((compact(f, 0) + compact(f, 1) + compact(f, 2)).norm(), 1e-15 * scale);
        }
        const Eigen::VectorXd u = (m.V * Eigen::Vector3d(0.3, -1.2, 0.7)).array() + 1e6;
        const Eigen::MatrixX3d g = face_gradient_from_basis(compact, m.F, u);
        const Eigen::MatrixX3d exact = face_gradient(m.V, m.F, u);
        EXPECT_LE((g - exact).cwiseAbs().maxCoeff(), 1e-6 * exact.cwiseAbs().maxCoeff());
        const Eigen::VectorXd constant = Eigen::VectorXd::Constant(m.V.rows(), 1e6);
        EXPECT_EQ(face_gradient_from_basis(compact, m.F, constant).cwiseAbs().maxCoeff(), 0.0);
    }
}

TEST(Divergence, IsMinusGradientTransposeTimesAreasAndMatchesCotanFormula) {
    std::mt19937 rng(11);
    std::normal_distribution<double> nd;
    for (const Mesh& m : test_meshes()) {
        Eigen::MatrixX3d X(m.F.rows(), 3);
        for (Eigen::Index f = 0; f < X.rows(); ++f) {
            X.row(f) = Eigen::RowVector3d(nd(rng), nd(rng), nd(rng));
        }
        const Eigen::VectorXd div = divergence(m.V, m.F, X);
        // Adjointness: Σ_i u_i (∇·X)_i = −Σ_f A_f ⟨∇u_f, X_f⟩ for every u.
        const Eigen::VectorXd u = Eigen::VectorXd::Random(m.V.rows());
        const Eigen::MatrixX3d g = face_gradient(m.V, m.F, u);
        const Eigen::VectorXd A = face_areas(m.V, m.F);
        double rhs = 0.0;
        for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
            rhs -= A[f] * g.row(f).dot(X.row(f));
        }
        EXPECT_NEAR(u.dot(div), rhs, 1e-9 * (1.0 + std::abs(rhs)));
        // Crane et al. 2013 Eq. 8 for tangent X: ½ Σ cot θ1 ⟨e1, X⟩ + cot θ2 ⟨e2, X⟩.
        Eigen::VectorXd crane = Eigen::VectorXd::Zero(m.V.rows());
        for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
            const Eigen::Vector3d p0 = m.V.row(m.F(f, 0)), p1 = m.V.row(m.F(f, 1)),
                                  p2 = m.V.row(m.F(f, 2));
            const Eigen::Vector3d n = (p1 - p0).cross(p2 - p0).normalized();
            Eigen::Vector3d x = X.row(f);
            x -= x.dot(n) * n;
            const Eigen::Vector3d p[3] = {p0, p1, p2};
            for (int c = 0; c < 3; ++c) {
                const Eigen::Vector3d e1 = p[(c + 1) % 3] - p[c], e2 = p[(c + 2) % 3] - p[c];
                auto cot_at = [&](int k) {
                    const Eigen::Vector3d a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
                    return a.dot(b) / a.cross(b).norm();
                };
                // θ1 is the angle opposite e1 (at corner c+2), θ2 opposite e2 (at corner c+1).
                crane[m.F(f, c)] +=
                    0.5 * (cot_at((c + 2) % 3) * e1.dot(x) + cot_at((c + 1) % 3) * e2.dot(x));
            }
        }
        // Normal components of X do not contribute to −GᵀAX (the basis is tangent).
        EXPECT_LT((div - crane).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + crane.cwiseAbs().maxCoeff()));
        // And ∇·∇ = L.
        const Eigen::VectorXd Lu = cotan_laplacian(m.V, m.F) * u;
        EXPECT_LT((divergence(m.V, m.F, g) - Lu).cwiseAbs().maxCoeff(), 1e-9);
    }
}

TEST(Divergence, RejectsWrongFieldLength) {
    const Mesh m = make_plane_patch(1.0, 1.0, 2, 2);
    EXPECT_THROW(divergence(m.V, m.F, Eigen::MatrixX3d::Zero(3, 3)), InvalidInput);
}

} // namespace
} // namespace ramus::geometry
