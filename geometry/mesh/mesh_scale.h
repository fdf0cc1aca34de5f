#pragma once
// The size of a vessel mesh that every world-unit style default scales with.
#include <Eigen/Core>

namespace ramus::geometry {
class Topology;
}

namespace ramus::geometry {

/// The size measures the world-unit style defaults scale with (passes/frame/style_settings.h,
/// resolve_lengths) and root detection's proxy is simplified to (root_detection.h). The
/// characteristic vessel radius r̄ = 2 |volume| / area is exact for the lateral surface of a
/// cylinder (2 pi r^2 L / 2 pi r L = r) and the area-weighted mean radius of a tree of tubes. Open
/// boundary loops are closed by flat fans about each loop's vertex centroid before the volume is
/// taken (divergence theorem about the vertex centroid); without them an open straight tube would
/// measure 2/3 of its volume (the missing caps become cones).
struct MeshScale {
    double area = 0.0;        ///< surface area (world units^2)
    double volume = 0.0;      ///< signed volume of the capped surface (< 0: normals inward)
    double open_volume = 0.0; ///< signed volume without the caps, about the vertex centroid
    int boundary_loops = 0;
    /// r̄ = 2 |volume| / area; for a degenerate surface (no area or volume) a tenth of the
    /// bounding-sphere radius.
    double radius = 0.0;
    bool inward() const { return volume < 0.0; }
};

/// Measures a triangle mesh (positions #V×3, faces #F×3, indices valid). Degenerate faces count
/// zero; non-manifold boundaries are capped loop by loop as geometry::Topology finds them.
MeshScale measure_mesh(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);
/// The same with the mesh's Topology already built (its boundary loops close the volume).
MeshScale measure_mesh(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                       const Topology& topology);

} // namespace ramus::geometry
