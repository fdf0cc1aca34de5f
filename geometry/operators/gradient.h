#pragma once
// Per-face gradient of a piecewise-linear vertex function: on face (i, j, k) with unit normal N and
// doubled area 2A, ∇u = Σ_c u_c (N × e_c)/(2A), e_c the edge opposite corner c (counter-clockwise).
// 2A carries the needle guard of triangle_geometry.h, so −Gᵀ·diag(A)·G equals the cotan Laplacian
// exactly. Faces whose corners all coincide get a zero gradient. O(#F).
#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace ramus::geometry {

/// Gradients of the hat functions: row 3f+c is ∇φ_c on face f (#F·3 × 3), in 1/length units.
Eigen::MatrixX3d gradient_basis(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);

/// ∇u per face (#F×3) for a vertex function u (#V), from a precomputed gradient_basis.
Eigen::MatrixX3d face_gradient_from_basis(const Eigen::MatrixX3d& basis, const Eigen::MatrixX3i& F,
                                          const Eigen::VectorXd& u);

/// The same basis as kept by the solvers: ∇φ_1 and ∇φ_2 per face in single precision (24 B per
/// face instead of 72; 93 MB less at 1.3M triangles), ∇φ_0 = −∇φ_1 − ∇φ_2. A gradient from it
/// takes vertex differences, (u_1 − u_0)∇φ_1 + (u_2 − u_0)∇φ_2, so a constant has none exactly;
/// single precision moves a gradient by ~1e-7 of itself, far below the discretization error.
class CompactGradientBasis {
public:
    CompactGradientBasis() = default;
    CompactGradientBasis(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);
    /// ∇φ_c on face f (c = 0, 1, 2).
    [[nodiscard]] Eigen::RowVector3d operator()(Eigen::Index f, int c) const {
        const float* r = rows_.data() + 6 * f;
        const Eigen::RowVector3d g1(r[0], r[1], r[2]), g2(r[3], r[4], r[5]);
        return c == 1 ? g1 : c == 2 ? g2 : Eigen::RowVector3d(-(g1 + g2));
    }
    [[nodiscard]] Eigen::Index face_count() const { return rows_.rows(); }

private:
    Eigen::Matrix<float, Eigen::Dynamic, 6, Eigen::RowMajor> rows_;
};

/// ∇u per face (#F×3) from a CompactGradientBasis (see there).
Eigen::MatrixX3d face_gradient_from_basis(const CompactGradientBasis& basis,
                                          const Eigen::MatrixX3i& F, const Eigen::VectorXd& u);
/// ∇u per face (#F×3). Throws InvalidInput on size mismatch or out-of-range indices.
Eigen::MatrixX3d face_gradient(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                               const Eigen::VectorXd& u);

/// The gradient as a sparse matrix G (3·#F × #V): row 3f+d is component d of ∇u on face f.
Eigen::SparseMatrix<double> gradient_matrix(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);

} // namespace ramus::geometry
