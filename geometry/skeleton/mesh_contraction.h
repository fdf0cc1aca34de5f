#pragma once
// Skeleton extraction by mesh contraction (Au, Tai, Chu, Cohen-Or, Lee 2008), as used by the
// paper's root-point detection (Section 3, Eq. 3): each iteration solves, in least squares,
//     [W_L·L; W_H]·p' = [0; W_H·p]
// through the normal equations (W_L²·LᵀL + W_H²)·p' = W_H²·p, with L the cotangent Laplacian of
// the current (contracted) positions. W_L starts at `initial_laplace_weight` and grows by
// `laplace_weight_growth` per iteration; W_H,i = W_H,0·sqrt(A_i⁰ / A_iᵗ) with A_i the one-ring area
// of vertex i. Iteration stops at an area-ratio threshold, an iteration cap, or when a step would
// blow the bounding box up by more than 20% (kept: the step before). The sparsity pattern of LᵀL is
// built and ordered once (SharedPatternOrdering: AMD, or nested dissection on fill-heavy meshes);
// every iteration refills it and factorizes numerically (Eigen's simplicial LDLᵀ, or CHOLMOD's
// supernodal LLᵀ where the factor fills in). Connectivity never changes: the result is the
// contracted position of every input vertex.
//
// Input: any triangle mesh (open boundaries and several components are fine; boundaries use the
// natural Neumann Laplacian). Vertices in no face stay where they are.
#include "geometry/mesh/mesh.h"

#include <Eigen/Core>
#include <vector>

namespace ramus::geometry {

/// Which quadratic energy each iteration minimizes.
enum class ContractionSystem {
    /// Paper Eq. (3), Au et al.: ‖W_L·L·p'‖² + ‖W_H·(p' − p)‖², normal equations
    /// (W_L²·LᵀL + W_H²)·p' = W_H²·p. LᵀL has the two-ring pattern: its factorization costs
    /// ~15–20× one of L (1.5 s per iteration at 110k vertices on the project machine).
    least_squares,
    /// The implicit (mean-curvature-flow) form: W_L·p'ᵀ(−L)p' + ‖W_H·(p' − p)‖², i.e.
    /// (W_H² − W_L·L)·p' = W_H²·p, with the pattern of L (one factorization ≈ 80 ms at 110k).
    /// Same weights, same fixed points (collapsed tubes), first instead of second order.
    implicit_flow,
};

struct ContractionOptions {
    ContractionSystem system = ContractionSystem::least_squares;
    /// W_L⁰. Au et al. give 10⁻³·sqrt(mean face area) for their models; that value is not
    /// scale-free (LᵀL is dimensionless, W_H is 1), so here the cotangent weights are used as is
    /// and W_L⁰ is a plain number: contraction of a tube of radius r needs W_L ≈ (r/ē)², and 2
    /// with s_L = 3 reaches the widest trunks of vessel meshes in 8–10 iterations.
    double initial_laplace_weight = 2.0;
    /// s_L, the growth of W_L per iteration (Au et al.: 3).
    double laplace_weight_growth = 3.0;
    /// Cap on W_L (Au et al.'s implementation: 2048).
    double max_laplace_weight = 2048.0;
    /// W_H⁰ (Au et al.: 1).
    double attraction_weight = 1.0;
    /// Cap on W_H (Au et al.'s implementation: 10⁴; a collapsed one-ring would pin infinitely).
    double max_attraction_weight = 1e4;
    /// Stop once total area / original area falls below this.
    double area_ratio_stop = 1e-3;
    /// A step counts as progress when it shrinks the smallest total area so far by at least this
    /// fraction.
    double min_area_decrease = 0.0;
    /// Steps without a new smallest area tolerated before stopping (noise can make the area
    /// rise for a step while wide parts still contract). The smallest-area positions are kept.
    int stall_patience = 2;
    /// Iteration cap.
    int max_iterations = 10;
    /// Edge weights ω = cot α + cot β are clamped to [min_cotan_weight, max_cotan_weight]: the
    /// guard for the needle and obtuse triangles contraction makes (a negative ω of a flattened
    /// triangle tends to −∞ and throws vertices off; with ω ≥ 0, −L is positive semidefinite).
    double min_cotan_weight = 0.0;
    double max_cotan_weight = 1e3;
};

struct ContractionResult {
    /// #V×3 contracted positions (row i belongs to input vertex i).
    Eigen::MatrixX3d positions;
    int iterations = 0;
    /// Total area after each iteration over the original area (length = iterations).
    std::vector<double> area_ratio;
    /// The iteration whose positions are returned (the smallest area; 0 = the input).
    int best_iteration = 0;
    /// Wall time: pattern build + analysis, and the iterations, in milliseconds.
    double setup_ms = 0.0;
    double iterate_ms = 0.0;
    /// Of iterate_ms: the numeric factorizations.
    double factorize_ms = 0.0;
};

/// Contracts `mesh` (Au et al. 2008). Throws InvalidInput for an empty or non-finite mesh or bad
/// options, SolverError if a factorization fails.
[[nodiscard]] ContractionResult contract_mesh(const Mesh& mesh,
                                              const ContractionOptions& options = {});

} // namespace ramus::geometry
