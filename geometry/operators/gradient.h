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
/// ∇u per face (#F×3). Throws InvalidInput on size mismatch or out-of-range indices.
Eigen::MatrixX3d face_gradient(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                               const Eigen::VectorXd& u);

/// The gradient as a sparse matrix G (3·#F × #V): row 3f+d is component d of ∇u on face f.
Eigen::SparseMatrix<double> gradient_matrix(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);

} // namespace ramus::geometry
