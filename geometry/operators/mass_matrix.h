#pragma once
// Lumped (barycentric) mass matrix: each vertex gets one third of the area of every incident
// triangle. Areas use the same needle guard as the Laplacian (triangle_geometry.h). O(#F).
#include <Eigen/Core>

namespace ramus::geometry {

/// Per-face area (#F), with the needle guard (exact for non-degenerate faces).
Eigen::VectorXd face_areas(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);

/// Diagonal of the lumped mass matrix (#V), in squared length units; sums to the surface area.
/// Vertices in no face get 0. Throws InvalidInput on out-of-range indices.
Eigen::VectorXd lumped_mass(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);

} // namespace ramus::geometry
