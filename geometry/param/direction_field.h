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
// On the real meshes they had these causes, each handled where it arises (UCoordinateSolver
// runs the steps in this order):
//   - Eq. (1)'s sign is a guess where c is far from ∇G (a junction's crotch, a bulge, a twisted
//     stretch of C): neighbouring faces pick opposite signs and Z diverges from the line between
//     them. orient_field blends towards ∇G where |cos∠(c, ∇G)| < kOrientationCosine.
//   - Smoothing averages a line field: where orientations disagree it produces directions across
//     or against ∇G again. orient_field runs a second time, on the smoothed field.
//   - The smoothing moves the source, and an axial C around a source inside a vessel diverges
//     from the whole cross-section ring through it: a neighbour of the source ended up below it
//     (U < 0) or a second minimum sat on that ring. steer_to_source makes Z = ∇G/|∇G| there.
//   - G itself was not a distance on needle meshes (coronary_tree_closed, octopus): the heat
//     method now runs on the intrinsic Delaunay triangulation (heat_geodesic.h).
//   - A vertex source on an open rim: ∇G runs along the rim; an automatic root there is the
//     whole loop instead (parameterize.h), and other rims (outlets, one-sided curvature) take ∇G.
//   - What is left after these: weak minima mid-branch (pulmonary_tree_capped: U = 0.43·max U,
//     its neighbours 0.02–0.17% of max U higher; octopus; 4 with a source inside the pulmonary
//     tree), where C's orientation flips along a stretch that ∇G crosses obliquely. The solver
//     finds them in U (spurious_minima) and makes Z = ∇G/|∇G| around each (steer_near_vertices,
//     one local vessel radius, doubled while one remains), then solves Eq. (2) again: the same
//     factorization, a new right-hand side. A minimum that survives sits where the input mesh's
//     cotan weights are negative (no discrete maximum principle: octopus with a source inside):
//     Eq. (2) on the intrinsic Delaunay triangulation's Poisson matrix (φ's) takes over there
//     when it leaves fewer. Left: coronary_tree_closed with a source inside a vessel keeps a
//     second minimum where G itself has spurious minima.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

namespace ramus::geometry {

inline constexpr int kDefaultFieldSmoothingIterations = 8;
/// C is trusted fully (z = ±c) where |cos∠(c, ∇G)| ≥ this (60°); below it z turns towards ∇G
/// in proportion. Larger values remove a few more minima on the real meshes but let G's corner
/// cutting into tight bends: at 0.85 a 180° bend of twice the tube radius spreads U over its
/// rings by 0.25 (G: 0.91; at 0.5: 0.06), at 0.6 a generated binary tree gains a maximum
/// mid-branch.
inline constexpr double kOrientationCosine = 0.5;
/// steer_to_source's zone: Z = ∇G/|∇G| up to kSourceZoneRadii vessel radii from the source
/// (the radius 1/κ from the median principal curvature max(|κ_min|, |κ_max|) of the curved
/// vertices near it, UCoordinateSolver), at least kSourceZoneEdges edges (the smoothing's reach,
/// √8 ≈ 3 rings) and at most kSourceZoneMaxFraction of max G (a short wide vessel: the aorta's
/// trunk is 2 radii long), fading to the smoothed Z at twice that. A source inside a vessel needs
/// the vessel's width: its axial C diverges from the whole cross-section ring through the source
/// (at 3 edges only, 2 of 5 interior sources kept a second minimum on that ring).
inline constexpr double kSourceZoneEdges = 3.0;
inline constexpr double kSourceZoneRadii = 2.0;
inline constexpr double kSourceZoneMaxFraction = 0.25;
/// U's repair of spurious minima (UCoordinateSolver::solve): at most this many rounds of
/// steer_near_vertices + Eq. (2), the radius doubling from one local vessel radius each round.
inline constexpr int kMinimumRepairRounds = 4;

/// Eq. (1): per face (#F×3), C flipped where it disagrees with ∇G (g_f). Faces with a zero or
/// non-finite g keep c.
///
/// With `anisotropy` (per face, ∈ [0, 1], see face_min_curvature_direction) — an extension of the
/// paper, on by default in UOptions — z_f = normalize(a_f·(±c_f) + (1 − a_f)·ĝ_f) with
/// a_f = min(1, 2·anisotropy_f) · min(1, |cos∠(c_f, g_f)| / kOrientationCosine): where the
/// curvature is nearly isotropic (round caps, tips, flat patches) C is noise, and where c is far
/// from ∇G its sign is a guess; the unit geodesic gradient ĝ takes over in proportion. Without
/// it, caps and junctions produce spurious extrema of U.
/// `threads`: faces split over that many threads (the same result for any count).
Eigen::MatrixX3d orient_field(const Eigen::MatrixX3d& C, const Eigen::MatrixX3d& gradient_G,
                              const Eigen::VectorXd* anisotropy = nullptr, int threads = 1);

/// Within `radius` of the source (by G, per face the mean of its corners) z_f = ĝ_f, fading
/// linearly to the given z_f at 2·radius; faces with a zero or non-finite g keep z_f. In place.
void steer_to_source(Eigen::MatrixX3d& Z, const Eigen::MatrixX3d& gradient_G,
                     const Eigen::MatrixX3i& F, const Eigen::VectorXd& G, double radius,
                     int threads = 1);

/// The vertices where U is below every finite one-ring neighbour (the pattern of `adjacency`,
/// as in smooth_field), except the sources; non-finite U (other components) is skipped.
std::vector<int> spurious_minima(const Eigen::SparseMatrix<double>& adjacency,
                                 const Eigen::VectorXd& U, const std::vector<int>& sources);

/// For each centre i in turn: z_f = ĝ_f on the faces with a corner within `radii[i]`
/// (Euclidean) of vertex `centers[i]`, fading linearly to the given z_f at 2·radii[i]; each ball
/// is grown over one-rings (`adjacency`), so a vessel passing close by is not in it. Faces with a
/// zero or non-finite g keep z_f. In place; one pass over the faces for all centres (the same
/// result as one centre after the other).
void steer_near_vertices(Eigen::MatrixX3d& Z, const Eigen::MatrixX3d& gradient_G,
                         const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                         const Eigen::SparseMatrix<double>& adjacency,
                         const std::vector<int>& centers, const std::vector<double>& radii);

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
