#pragma once
// Principal curvatures and directions per vertex after Rusinkiewicz 2004 ("Estimating curvatures
// and their derivatives on triangle meshes", 3DPVT): per-face second fundamental form fitted by
// least squares to the differences of the vertex normals along the three edges, rotated into each
// vertex's tangent frame and averaged with Voronoi-area weights (Meyer et al. 2003 mixed areas).
// Vertex normals use Max's (1999) weights. Sign: with outward (counter-clockwise) faces a sphere
// of radius r has κ = +1/r; a cylinder κ_min = 0 along its axis and κ_max = 1/r.
//
// Also the per-face minimal-curvature direction C of the paper (Sec. 3, after [Rus04]): the three
// vertex tensors rotated into the face plane and averaged, then the eigenvector of the smaller
// eigenvalue. C is a line field (c ~ −c); its sign here is arbitrary.
//
// Boundaries: boundary vertices use their incident faces only (one-sided estimate). Degenerate
// faces get no weight. O(#V + #F). Curvatures are in 1/length.
#include <Eigen/Core>

namespace ramus::geometry {

/// A vertex whose larger absolute principal curvature is below kPlanarCurvature / (bounding-box
/// diagonal) — flatter than a tube a quarter of the mesh wide, e.g. a flat cap's disc — says
/// nothing about the local tube radius (u_features, the U source zone).
inline constexpr double kPlanarCurvature = 4.0;

struct Curvature {
    Eigen::VectorXd k_min, k_max; ///< #V, principal curvatures, k_min ≤ k_max
    Eigen::MatrixX3d dir_min;     ///< #V×3 unit tangent direction of k_min
    Eigen::MatrixX3d dir_max;     ///< #V×3 unit tangent direction of k_max
    Eigen::VectorXd mean;         ///< #V, (k_min + k_max)/2
    Eigen::MatrixX3d normals;     ///< #V×3 unit vertex normals
    /// Second fundamental form per vertex in its frame (frame_u, n × frame_u): (a, b, c) with
    /// II = [a b; b c]. #V×3 and #V×3.
    Eigen::MatrixX3d tensor;
    Eigen::MatrixX3d frame_u;
};

/// Curvature of V (#V×3), F (#F×3). Throws InvalidInput on bad indices or an empty mesh.
Curvature compute_curvature(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);

/// Per-face unit minimal-curvature direction C (#F×3, in each face's plane) from a Curvature of
/// the same mesh. Faces whose averaged tensor is isotropic get the direction of the first edge.
/// If `anisotropy` is given it receives per face (κ_max − κ_min)/(|κ_min| + |κ_max|) ∈ [0, 1] of
/// the averaged tensor: 1 on a cylinder, 0 where C is meaningless (umbilic or flat: caps, tips).
Eigen::MatrixX3d face_min_curvature_direction(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                              const Curvature& curvature,
                                              Eigen::VectorXd* anisotropy = nullptr);

} // namespace ramus::geometry
