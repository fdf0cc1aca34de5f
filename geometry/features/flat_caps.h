#pragma once
// Flat caps: planar discs that close clipped vessel ends (SimVascular and similar modelling
// tools cap every inlet/outlet with a planar patch that meets the wall at a sharp rim).
//
// A flat cap is the closed-mesh form of an open boundary loop: the vessel was clipped there.
// Such an end need not contract to a skeleton tip (a short wide stub, or an inlet next to which
// side branches leave, contracts to a junction), so root detection treats it like a boundary
// loop: one end-point per cap, its width the mean rim radius.
//
// Detection: faces are grown into maximal coplanar regions (every vertex of a joined face lies
// within `plane_tolerance` × mean edge length of the region's area-weighted plane; seeds in order
// of decreasing face area). A region is a cap when
//   - its boundary is one closed loop of at least `min_rim_vertices` vertices, none on a mesh
//     boundary, and the region has at least `min_faces` faces;
//   - it is disc-like: area ≥ `min_disc_fill` × π·R², R the mean distance of the rim vertices from
//     the rim centroid (a strip along a straight tube is planar but thin);
//   - its rim is sharp: the median angle between the cap plane and the faces just outside it is
//     at least `min_rim_angle_deg` (a smooth surface continues the plane; a cap meets the wall at
//     roughly a right angle);
//   - it is not a crease next to a much larger cap (radius below `crease_size` × that cap's): its
//     centroid is farther than `crease_reach` × its radius from that cap's rim.
//
// Coplanar regions joined across an edge (same plane within 5 degrees and 5 × the tolerance) are
// one region: the growth order can split a plane of needle triangles.
//
// The defaults are strict on purpose: small planar patches of a few faces occur at creases (a
// cap's corner, faceted walls) and fill their rim poorly; a small true cap is a thin vessel end,
// which the sphere test of root detection finds anyway. What the sphere test cannot see are wide
// ends that contract to a junction, and those are large, well-filled discs.
//
// Input: any triangle mesh (orientation irrelevant; non-manifold edges stop a region). Lengths in
// the mesh's units.
#include "geometry/mesh/mesh.h"
#include "geometry/mesh/topology.h"

#include <Eigen/Core>
#include <vector>

namespace ramus::geometry {

struct FlatCapOptions {
    /// Plane tolerance as a fraction of the mesh's mean edge length.
    double plane_tolerance = 0.02;
    double min_rim_angle_deg = 45.0;
    double min_disc_fill = 0.9;
    int min_rim_vertices = 10;
    int min_faces = 3;
    /// A cap smaller than crease_size × a larger cap's radius whose centroid lies within
    /// crease_reach × its own radius of that cap's rim is dropped.
    double crease_reach = 3.0;
    double crease_size = 0.25;
};

struct FlatCap {
    std::vector<int> faces;
    /// The rim as an ordered vertex loop.
    std::vector<int> rim;
    /// Every vertex of the cap (rim included), sorted.
    std::vector<int> vertices;
    /// Length-weighted rim centroid, unit plane normal (sign arbitrary), mean rim radius.
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
    double radius = 0.0;
    double area = 0.0;
    /// Median angle between the cap plane and the faces outside its rim (degrees).
    double rim_angle_deg = 0.0;
};

/// The flat caps of `mesh` (`topology` must be built from mesh.F), largest radius first. Throws
/// InvalidInput for bad options.
[[nodiscard]] std::vector<FlatCap> find_flat_caps(const Mesh& mesh, const Topology& topology,
                                                  const FlatCapOptions& options = {});

} // namespace ramus::geometry
