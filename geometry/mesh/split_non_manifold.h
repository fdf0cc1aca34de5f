#pragma once
// Non-manifold repair by vertex splitting (issue 13, deliverable 6). Faces are joined across an
// edge when they continue one sheet there: across every manifold edge (two faces), and across a
// non-manifold edge (three or more faces) for the two faces of one patch (the faces connected
// through manifold edges) when that patch has exactly two faces on the edge. Around every vertex
// the joined faces form fans; a vertex with more than one fan gets one copy per fan. So two
// tubes that touch along a line (a segmentation artifact) come apart as two closed tubes, a fin
// or a page of a "book" of faces comes off as its own sheet, and a bowtie vertex opens up. G and
// U then see the surfaces apart instead of a heat flow that leaks between them.
//
// Why the result is manifold: at every edge the joins are a matching (a face is joined to at most
// one other face across an edge). Around a vertex a, faces are the edges of its link graph and an
// edge (a, b) is a link vertex; with the joins as the only connections at link vertices, each fan
// is a path or a cycle of the link, which holds at most two of the faces on any edge (a, b). So
// after the split every edge has one or two faces.
#include "geometry/mesh/topology.h"

#include <Eigen/Core>
#include <vector>

namespace ramus::geometry {

struct ManifoldSplit {
    FaceMatrix F; ///< the faces on the split vertices (same order and winding as the input)
    /// #V_out: the input vertex each output vertex is (a copy of); the first vertex_count entries
    /// are the identity, copies are appended after them.
    std::vector<int> origin;
    long vertices_added = 0;          ///< copies made (0: the input was vertex-manifold)
    long vertices_split = 0;          ///< input vertices that got at least one copy
    long non_manifold_edges_left = 0; ///< edges still on three or more faces (0: see above)
};

/// Splits the non-manifold vertices of F (indices < vertex_count). The fan of the first face
/// Topology::vertex_faces lists keeps the original index.
ManifoldSplit split_non_manifold(const FaceMatrix& F, Eigen::Index vertex_count);

} // namespace ramus::geometry
