#pragma once
// Cotangent Laplacian of a triangle mesh (Pinkall–Polthier 1993; Meyer et al. 2003), assembled in
// O(#V + #F). Sign convention: negative semidefinite, (L u)_i = ½ Σ_j (cot α_ij + cot β_ij)(u_j −
// u_i): off-diagonals +½(cot α + cot β), diagonal = −(row sum of off-diagonals), so L·1 = 0 and L =
// Lᵀ. This is the *integrated* (weak) Laplacian: L = −Gᵀ·diag(face area)·G with G the per-face
// gradient (geometry/operators/gradient.h) and ∇·(∇u) = L u with the divergence of divergence.h.
//
// Needle guard: each face's doubled area is floored at 1e-6·(l0²+l1²+l2²) before cot = dot/area,
// which keeps every element matrix positive semidefinite (obtuse faces still give negative
// cotangents: L is not an M-matrix on non-Delaunay meshes, as with every cotan Laplacian).
// Boundaries: the natural (Neumann) operator; vertices in no face get an empty row/column.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

namespace ramus::geometry {

/// L for positions V (#V×3) and triangles F (#F×3, indices in [0, #V)); #V×#V, column-major,
/// compressed, with the diagonal always stored. Throws InvalidInput on out-of-range indices.
Eigen::SparseMatrix<double> cotan_laplacian(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);

/// Builds the compressed-column sparsity pattern of L once for a connectivity F and refills only
/// the values for new positions (mesh contraction reassembles every iteration; heat geodesics
/// reuse the pattern for M − tL and −L + εM). setFromTriplets is ~50× slower than a refill.
class CotanLaplacianAssembler {
public:
    /// Pattern for F over vertex_count vertices. Throws InvalidInput on out-of-range indices.
    CotanLaplacianAssembler(const Eigen::MatrixX3i& F, Eigen::Index vertex_count);

    /// Refills the values for positions V (same vertex count) and returns the matrix.
    const Eigen::SparseMatrix<double>& assemble(const Eigen::MatrixX3d& V);
    /// Writes L's values for V into `values` (length nonzeros(), in the pattern's order); lets a
    /// caller fill its own matrix of the same pattern without copying.
    void assemble_values(const Eigen::MatrixX3d& V, double* values) const;

    /// The matrix as last assembled (all zero values before the first assemble()).
    [[nodiscard]] const Eigen::SparseMatrix<double>& matrix() const { return L_; }
    /// Index into the value array of the diagonal entry of each vertex.
    [[nodiscard]] const std::vector<int>& diagonal_slots() const { return diag_slot_; }
    [[nodiscard]] Eigen::Index nonzeros() const { return L_.nonZeros(); }
    /// Per face f and corner k, entries 6f+2k and 6f+2k+1: the value slots of (i, j) and (j, i)
    /// for the edge opposite corner k. An undirected edge whose slot occurs once is a boundary
    /// edge.
    [[nodiscard]] const std::vector<int>& edge_slots() const { return edge_slot_; }

private:
    Eigen::MatrixX3i F_;
    Eigen::SparseMatrix<double> L_;
    std::vector<int> diag_slot_; // per vertex
    std::vector<int> edge_slot_; // per face, 6 entries: for corner k the slots (i,j) and (j,i)
};

} // namespace ramus::geometry
