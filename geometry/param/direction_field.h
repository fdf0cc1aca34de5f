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
//
// U's spurious minima and negative values (issue 13, ../shared/U-MINIMA.md) are sources of Z.
// One cause is handled here: the smoothing moves the source, and an axial C around a source
// inside a vessel diverges from the whole cross-section ring, so a neighbour of the source ended
// up below it (U < 0 on 7 of 10 real meshes) or a second minimum sat on that ring.
// steer_to_source makes Z = ∇G/|∇G| near the source: U ≥ 0 on every real mesh but
// coronary_tree_closed. Measured and left for the next step (the closing note of issue 13): the
// other minima come from Eq. (1)'s sign where c is far from ∇G (blending at |cos| 0.85, or
// orienting the smoothed field again, removes most of them on the real meshes but costs
// axis-following in tight bends and end-/branch points on generated trees), and on needle meshes
// from the input mesh's negative cotan weights (HeatGeodesicOptions::intrinsic_potential).

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace ramus::geometry {

inline constexpr int kDefaultFieldSmoothingIterations = 8;
/// orient_field's saturation of |cos∠(c, ∇G)|: C is trusted fully from 60° on.
inline constexpr double kOrientationCosine = 0.5;
/// steer_to_source's zone: Z = ∇G/|∇G| up to kSourceZoneRadii vessel radii from the source
/// (the radius 1/κ from the median principal curvature max(|κ_min|, |κ_max|) of the vertices
/// within kSourceZoneEdges mean edge lengths), at least kSourceZoneEdges edges (the smoothing's
/// reach, √8 ≈ 3 rings) and at most kSourceZoneMaxFraction of max G, fading to the smoothed Z at
/// twice that. A source inside a vessel needs the vessel's width: its axial C diverges from the
/// whole cross-section ring through the source (at 3 edges only, 2 of 5 interior sources kept a
/// second minimum on that ring).
inline constexpr double kSourceZoneEdges = 3.0;
inline constexpr double kSourceZoneRadii = 2.0;
inline constexpr double kSourceZoneMaxFraction = 0.1;

/// Eq. (1): per face (#F×3), C flipped where it disagrees with ∇G (g_f). Faces with a zero or
/// non-finite g keep c.
///
/// With `anisotropy` (per face, ∈ [0, 1], see face_min_curvature_direction) — an extension of the
/// paper, on by default in UOptions — z_f = normalize(a_f·(±c_f) + (1 − a_f)·ĝ_f) with
/// a_f = min(1, 2·anisotropy_f) · min(1, |cos∠(c_f, g_f)| / kOrientationCosine): where the
/// curvature is nearly isotropic (round caps, tips, flat patches) C is noise, and where c is far
/// from ∇G its sign is a guess; the unit geodesic gradient ĝ takes over in proportion. Without
/// it, caps and junctions produce spurious extrema of U.
Eigen::MatrixX3d orient_field(const Eigen::MatrixX3d& C, const Eigen::MatrixX3d& gradient_G,
                              const Eigen::VectorXd* anisotropy = nullptr);

/// Within `radius` of the source (by G, per face the mean of its corners) z_f = ĝ_f, fading
/// linearly to the given z_f at 2·radius; faces with a zero or non-finite g keep z_f. In place.
void steer_to_source(Eigen::MatrixX3d& Z, const Eigen::MatrixX3d& gradient_G,
                     const Eigen::MatrixX3i& F, const Eigen::VectorXd& G, double radius);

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
