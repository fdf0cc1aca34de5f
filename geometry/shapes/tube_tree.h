#pragma once
// Generated branching tube trees with known answers (tips, root, junctions, radii), for tests,
// benchmarks and the built-in demo (`ramus demo`).
//
// A tree is a list of segments: polyline centre lines with a radius per point. The surface is the
// zero level set of an implicit function — per segment the exact distance to its chain of round
// cones (convex hulls of consecutive spheres), segments joined by a polynomial smooth minimum —
// polygonized by marching tetrahedra (Kuhn subdivision, vertices shared per grid edge, so the
// result is watertight and manifold), then relaxed tangentially and projected back onto the
// implicit surface for triangle quality. Capped ends are rounded (hemispherical tips); open ends
// are clipped by a plane across the tube, leaving one planar boundary loop each.
//
// The output mesh is a single component, consistently oriented with normals pointing outward
// (positive signed volume); capped: Euler characteristic 2; with b open ends: 2 − b.
#include "geometry/mesh/mesh.h"

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace ramus::geometry {

/// One tube: a centre-line polyline with a radius per point (same length, ≥ 2 points, radii > 0,
/// consecutive points farther apart than their radius difference). `parent` is the index of the
/// segment it branches from (−1 for the trunk, which must be segment 0; a parent index is
/// always smaller than the segment's own). A child starts at (or near) its parent's last point.
struct TubeSegment {
    std::vector<Eigen::Vector3d> points;
    std::vector<double> radii;
    int parent = -1;
};

/// An end of the tree: a rounded tip (capped) or a boundary loop (open).
struct TubeEnd {
    /// Capped: the apex of the hemispherical tip. Open: the centre of the clipping circle.
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    /// Unit centre-line direction pointing out of the tree at this end.
    Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
    /// Tube radius at the end.
    double radius = 0.0;
    bool open = false;
    int segment = -1;
};

/// A branching: the parent's last centre-line point, where the children start.
struct TubeJunction {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    /// Radius of the parent tube at the junction (the local tube size).
    double radius = 0.0;
    int parent = -1;
    std::vector<int> children;
};

enum class TubeEnds {
    capped, ///< every end rounded (closed surface)
    open,   ///< every end clipped (root and tips are boundary loops)
    mixed,  ///< the root and every second tip clipped, the others capped
};

struct TubeTreeOptions {
    /// Wanted triangle count (met within ~20%; raised where the thinnest tube needs it).
    int target_triangles = 20000;
    /// Vertex noise: each vertex moves by a random vector of length ≤ noise × its local radius.
    double noise = 0.0;
    /// Seed of the noise (and of nothing else: the shapes are fixed).
    std::uint32_t seed = 1;
    TubeEnds ends = TubeEnds::capped;
    /// If non-empty, overrides `ends`: indices of the ends to clip, 0 = root, i + 1 = tips[i].
    std::vector<int> open_end_indices;
    /// Smooth-union blend width at junctions, as a fraction of the child's start radius.
    double blend = 0.5;
    /// Tangential relaxation + projection rounds after polygonization.
    int relax_iterations = 4;
};

/// The generated mesh and its ground truth (all in the same length units as the segments).
struct TubeTree {
    Mesh mesh;
    std::vector<TubeSegment> segments;
    /// The trunk's free end (segment 0, first point).
    TubeEnd root;
    /// The free ends of the leaf segments, in segment order (the root is not among them).
    std::vector<TubeEnd> tips;
    std::vector<TubeJunction> junctions;
    /// Per vertex: the radius of the nearest tube (#V).
    Eigen::VectorXd local_radius;
    /// Grid spacing the surface was polygonized with.
    double grid_spacing = 0.0;
};

/// The fixed test shapes. Radii are in the same units as the positions (trunk radius 1 except
/// where noted).
enum class TubeShape {
    y,          ///< a trunk and two children
    binary3,    ///< three levels: trunk, 2, 4 (4 tips, 3 junctions)
    wide_trunk, ///< trunk radius 2.5, two children of radius 0.6 and 0.5
    bent,       ///< one tube bent by 120°, radius 1 → 0.7 (no junction, one tip)
};

/// Centre lines of a fixed shape.
[[nodiscard]] std::vector<TubeSegment> tube_shape_segments(TubeShape shape);

/// Surface + ground truth of any tree. Throws InvalidInput for malformed segments or options.
[[nodiscard]] TubeTree make_tube_tree(std::vector<TubeSegment> segments,
                                      const TubeTreeOptions& options = {});
[[nodiscard]] TubeTree make_tube_tree(TubeShape shape, const TubeTreeOptions& options = {});

/// The built-in demo vessel tree: deterministic from the seed, 4 levels of branching (15
/// segments, 8 tips) with radii shrinking along the tree (Murray-like factor ≈ 0.75 per level),
/// gently curved branches, capped ends, ~40k triangles. Generates in well under a second.
[[nodiscard]] TubeTree make_demo_vessel_tree(std::uint32_t seed = 1);

} // namespace ramus::geometry
