#include "geometry/operators/gradient.h"

#include "geometry/error.h"
#include "geometry/operators/triangle_geometry.h"

#include <vector>

namespace ramus::geometry {

namespace {

void check_indices(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
    if (F.size() > 0 && (F.minCoeff() < 0 || F.maxCoeff() >= V.rows())) {
        throw InvalidInput("triangle vertex index out of range");
    }
}

// ∇φ_c of face f into g[c] (zero for a face whose corners coincide).
void face_basis(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, Eigen::Index f,
                Eigen::Vector3d g[3]) {
    const Eigen::Vector3d p[3] = {V.row(F(f, 0)), V.row(F(f, 1)), V.row(F(f, 2))};
    const Eigen::Vector3d cross = (p[1] - p[0]).cross(p[2] - p[0]);
    const double len = cross.norm();
    const double dbl = detail::guarded_double_area(p[0], p[1], p[2]);
    if (len <= 0.0 || dbl <= 0.0) {
        g[0] = g[1] = g[2] = Eigen::Vector3d::Zero();
        return;
    }
    const Eigen::Vector3d N = cross / len;
    for (int c = 0; c < 3; ++c) {
        const Eigen::Vector3d e = p[(c + 2) % 3] - p[(c + 1) % 3];
        g[c] = N.cross(e) / dbl;
    }
}

} // namespace

Eigen::MatrixX3d gradient_basis(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
    check_indices(V, F);
    Eigen::MatrixX3d B(3 * F.rows(), 3);
    Eigen::Vector3d g[3];
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        face_basis(V, F, f, g);
        for (int c = 0; c < 3; ++c) {
            B.row(3 * f + c) = g[c].transpose();
        }
    }
    return B;
}

CompactGradientBasis::CompactGradientBasis(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
    check_indices(V, F);
    rows_.resize(F.rows(), 6);
    Eigen::Vector3d g[3];
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        face_basis(V, F, f, g);
        rows_.row(f) << g[1].transpose().cast<float>(), g[2].transpose().cast<float>();
    }
}

Eigen::MatrixX3d face_gradient_from_basis(const CompactGradientBasis& basis,
                                          const Eigen::MatrixX3i& F, const Eigen::VectorXd& u) {
    Eigen::MatrixX3d g(F.rows(), 3);
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        const double u0 = u[F(f, 0)];
        g.row(f) = (u[F(f, 1)] - u0) * basis(f, 1) + (u[F(f, 2)] - u0) * basis(f, 2);
    }
    return g;
}

Eigen::MatrixX3d face_gradient_from_basis(const Eigen::MatrixX3d& basis, const Eigen::MatrixX3i& F,
                                          const Eigen::VectorXd& u) {
    Eigen::MatrixX3d g(F.rows(), 3);
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        g.row(f) = u[F(f, 0)] * basis.row(3 * f) + u[F(f, 1)] * basis.row(3 * f + 1) +
                   u[F(f, 2)] * basis.row(3 * f + 2);
    }
    return g;
}

Eigen::MatrixX3d face_gradient(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                               const Eigen::VectorXd& u) {
    if (u.size() != V.rows()) {
        throw InvalidInput("vertex function has the wrong length");
    }
    return face_gradient_from_basis(gradient_basis(V, F), F, u);
}

Eigen::SparseMatrix<double> gradient_matrix(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
    const Eigen::MatrixX3d B = gradient_basis(V, F);
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(static_cast<size_t>(F.rows()) * 9);
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        for (int c = 0; c < 3; ++c) {
            for (int d = 0; d < 3; ++d) {
                t.emplace_back(static_cast<int>(3 * f + d), F(f, c), B(3 * f + c, d));
            }
        }
    }
    Eigen::SparseMatrix<double> G(3 * F.rows(), V.rows());
    G.setFromTriplets(t.begin(), t.end());
    return G;
}

} // namespace ramus::geometry
