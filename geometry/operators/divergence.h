#pragma once
// Integrated per-vertex divergence of a per-face tangent vector field X (Crane et al. 2013, Eq. 8:
// (∇·X)_i = ½ Σ_f cot θ1 ⟨e1, X_f⟩ + cot θ2 ⟨e2, X_f⟩), computed as its equivalent −Gᵀ·diag(A)·X,
// so that ∇·(∇u) = L u with the cotan Laplacian of cotan_laplacian.h (same sign: L is NSD).
// Natural boundary: boundary fluxes are not added. O(#F).
#include <Eigen/Core>

namespace ramus::geometry {

/// ∇·X per vertex (#V), X per face (#F×3); in length units (integrated over vertex areas).
/// Throws InvalidInput on size mismatch or out-of-range indices.
Eigen::VectorXd divergence(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                           const Eigen::MatrixX3d& X);

/// The same from a precomputed gradient_basis (#F·3×3) and face_areas (#F); vertex_count = #V.
Eigen::VectorXd divergence_from_basis(const Eigen::MatrixX3d& basis, const Eigen::VectorXd& areas,
                                      const Eigen::MatrixX3i& F, const Eigen::MatrixX3d& X,
                                      Eigen::Index vertex_count);

} // namespace ramus::geometry
