#pragma once
// Timing split of the automatic end-points and root (paper Section 3) and of the U features
// (Section 4.1) on one cleaned mesh, for `ramus bench geometry`.
#include "geometry/mesh/mesh.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace ramus::app {

/// Runs geometry::detect_root on `cleaned_mesh` (the mesh after clean_mesh, any number of
/// components), then the U features from `u` (#V; computed here from the detected root with
/// geometry::compute_u when null, its time reported apart as "u" and not in "total").
/// Returns
///   {"vertices", "triangles", "endpoints", "flat_caps", "root_vertex",
///    "contraction_iterations", "u_endpoints", "u_branch_points",
///    "timings_ms": {"setup", "contraction", "sphere_test", "clustering", "curvature",
///                   "endpoints_and_root", "u_features", "total"[, "u"]}}
/// with wall times in milliseconds: setup = topology; sphere_test = k-d tree and the per-vertex
/// sphere tests; clustering = candidate clusters, tips, verification, loops, flat caps and the
/// root choice; curvature = the end-points' mean curvature; endpoints_and_root = the whole
/// detect_root call; total = endpoints_and_root + u_features. Throws what detect_root /
/// compute_u / extract_u_features throw; InvalidInput when `u` has the wrong length; Error when
/// no end-point is found (without `u`).
nlohmann::json time_root_detection(const geometry::Mesh& cleaned_mesh,
                                   const Eigen::VectorXd* u = nullptr);

} // namespace ramus::app
