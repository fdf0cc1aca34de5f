#pragma once
// The field Z of the paper (Sec. 3, "Object-space: U"), whose potential is U:
//   Eq. (1)    z_f = c_f if ⟨c_f, ∇G_f⟩ ≥ 0, else −c_f      (C: minimal-curvature line field)
// then Laplacian smoothing in the dual graph (per vertex) and lifting back to the faces:
//   1. face → vertex: area-weighted mean of the incident z_f, each sign-aligned with the running
//      sum (a line field averaged naively cancels), projected into the vertex tangent plane;
//   2. `iterations` Jacobi steps z_v ← mean(z_v, aligned z_u over the one-ring), re-projected;
//   3. vertex → face: mean of the three corners, each aligned with the face's Eq. (1) z_f,
//      projected into the face plane and normalized (faces whose mean cancels keep Eq. (1)).
// Smoothing counts rings, not lengths: scale-free. The default of 8 iterations spreads each
// direction over about √8 ≈ 3 rings — enough to remove per-triangle noise of C on real meshes
// while keeping bends of tubes a few rings wide. O(iterations · (#V + #F)).
#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace ramus::geometry {

inline constexpr int kDefaultFieldSmoothingIterations = 8;

/// Eq. (1): per face (#F×3), C flipped where it disagrees with ∇G (g_f). Faces with a zero or
/// non-finite g keep c.
///
/// With `anisotropy` (per face, ∈ [0, 1], see face_min_curvature_direction) — an extension of the
/// paper, on by default in UOptions — z_f = normalize(a_f·(±c_f) + (1 − a_f)·ĝ_f): where the
/// curvature is nearly isotropic (round caps, tips, flat patches) C is noise, and the unit
/// geodesic gradient ĝ takes over. Without it, caps produce spurious extrema of U.
Eigen::MatrixX3d orient_field(const Eigen::MatrixX3d& C, const Eigen::MatrixX3d& gradient_G,
                              const Eigen::VectorXd* anisotropy = nullptr);

/// Smooths an oriented face field Z (#F×3) as described above and returns unit face vectors.
/// `adjacency`: any #V×#V matrix whose column v stores v's one-ring (e.g. the cotan Laplacian's
/// pattern; the diagonal entry is skipped); `vertex_normals` #V×3 unit; `face_areas` #F.
/// `threads` > 1 splits the Jacobi sweeps and the lifting over that many threads; the result is
/// the same for every thread count (each output is written by one thread, in the same order).
Eigen::MatrixX3d smooth_field(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                              const Eigen::MatrixX3d& Z,
                              const Eigen::SparseMatrix<double>& adjacency,
                              const Eigen::MatrixX3d& vertex_normals,
                              const Eigen::VectorXd& face_areas, int iterations, int threads = 1);

} // namespace ramus::geometry
