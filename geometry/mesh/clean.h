#pragma once
// Mesh cleaning before any computation (issue 3, "Mesh input and cleaning"): weld duplicate
// vertices, drop degenerate and duplicate triangles, split non-manifold edges and vertices (one
// copy per fan, split_non_manifold.h), select connected components, orient every triangle
// consistently and outward. Lengths are
// relative to the bounding-box diagonal, so files in metres, millimetres or micrometres behave
// the same. Vertex fields follow their vertices through welding and removal.
#include "geometry/mesh/mesh.h"

#include <memory>
#include <string>

namespace ramus::geometry {

class Topology;

enum class ComponentSelection {
    largest, ///< keep the component with the most triangles (first one on ties)
    all,     ///< keep every component
};

struct CleanOptions {
    /// Vertices closer than weld_tolerance × bbox diagonal are merged into the lowest-index one
    /// (greedy, in index order). 0 merges only identical positions; < 0 disables welding.
    double weld_tolerance = 1e-7;
    /// A triangle is degenerate when |(b-a)×(c-a)| <= degenerate_tolerance × (longest edge)²,
    /// i.e. its largest angle is within about this many radians of 180°, or it has a zero-length
    /// edge. Needles with small but real angles (real vessel caps have 0.005°) are kept.
    double degenerate_tolerance = 1e-12;
    ComponentSelection components = ComponentSelection::largest;
    /// Orient triangles consistently (breadth-first over manifold edges) and outward (positive
    /// enclosed volume; open patches are closed with centroid fans over their boundary loops).
    bool orient = true;
    /// Split non-manifold vertices, one copy per fan (split_non_manifold.h); off: they stay and
    /// the report counts them.
    bool split_non_manifold = true;
    /// Hand the Topology that cleaning builds to the caller (CleanReport::topology) where it is
    /// the output mesh's (no face flipped, no vertex dropped): parameterize can take it instead
    /// of building its own (~0.3 s at 1.3M triangles).
    bool keep_topology = false;
};

struct CleanReport {
    long vertices_in = 0, faces_in = 0;   ///< before cleaning
    long vertices_out = 0, faces_out = 0; ///< after cleaning
    long vertices_welded = 0;             ///< vertices merged into another one
    long vertices_removed_unreferenced = 0;
    long faces_removed_degenerate = 0;
    long faces_removed_duplicate = 0;  ///< same three vertices as an earlier face, any order
    long faces_removed_components = 0; ///< in components that were not kept
    long non_manifold_edges = 0;       ///< edges with more than two faces
    long non_manifold_vertices = 0;    ///< vertices with more than one fan (bowties)
    long vertices_split = 0;           ///< (welded) input vertices split into one copy per fan
    long vertices_added = 0;           ///< copies the split added
    long components = 0;               ///< connected components found
    long components_kept = 0;
    long boundary_loops = 0;        ///< in the output mesh
    long boundary_edges = 0;        ///< in the output mesh
    long faces_flipped = 0;         ///< flipped to agree with their neighbours
    long orientation_conflicts = 0; ///< manifold edges still inconsistent (non-orientable)
    long flipped_to_outward = 0;    ///< orientation patches reversed to face outward
    long faces_flipped_to_outward = 0;
    double signed_volume = 0.0; ///< of the output (open boundaries closed by centroid fans)
    double weld_distance = 0.0; ///< absolute welding distance used
    /// #V_in: the output index of every input vertex (its weld target's; of a split vertex the
    /// copy of its first fan), -1 if removed.
    Eigen::VectorXi vertex_map;
    /// #V_out: the input vertex every output vertex stands for (the lowest-numbered of those
    /// welded into it); split copies name the vertex they were split from.
    Eigen::VectorXi input_vertex;
    /// With CleanOptions::keep_topology: the output mesh's Topology where cleaning's own is it
    /// (null where faces were flipped or vertices dropped).
    std::shared_ptr<const Topology> topology;

    /// Multi-line human-readable summary (for --verbose).
    [[nodiscard]] std::string to_string() const;
};

/// The cleaned mesh's index of input vertex `v` (report.vertex_map; the identity when the map is
/// not of `input_vertices` entries), for a root given in the input's numbering. Throws
/// InvalidInput "<what> V is out of range ..." or "<what> V was removed by cleaning ...".
[[nodiscard]] int cleaned_vertex_index(const CleanReport& report, long input_vertices, long v,
                                       const std::string& what = "vertex");

/// Cleans `mesh` in place. Throws InvalidInput for unusable input (see validate_mesh) and
/// TopologyError when no triangle survives or an edge stays on three or more faces.
CleanReport clean_mesh(Mesh& mesh, const CleanOptions& options = {});

} // namespace ramus::geometry
