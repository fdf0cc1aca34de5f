#pragma once
// Critical points of a vertex function on one-rings (../shared/DESIGN.md, `u_critical` of the
// param report): a vertex is a local minimum (maximum) when the function there is below (above)
// its value at every one-ring neighbour; a connected plateau of equal values counts once, as a
// minimum when every neighbour of the plateau is higher, a maximum when every one is lower.
// Saddles are counted on the symbolically perturbed function (equal values ordered by vertex
// index, as extract_u_features does): four or more sign regions around a vertex that has no
// neighbour of equal value (inside a plateau, e.g. U's zero on a source set, the index order is
// arbitrary). On a vessel tree
// with the source at the root, minima = 1 and maxima = the number of ends.
#include "geometry/mesh/topology.h"

#include <Eigen/Core>

namespace ramus::geometry {

struct UCriticalPoints {
    int minima = 0;
    int maxima = 0;
    int saddles = 0;
};

/// Counts the critical points of f (#V; non-finite values, e.g. +inf of other components, are
/// ignored together with their edges) on the mesh F (#F×3, vertex count f.size()). Throws
/// InvalidInput for bad indices or a length mismatch.
[[nodiscard]] UCriticalPoints count_critical_points(const Eigen::MatrixX3i& F,
                                                    const Eigen::VectorXd& f);
/// The same on a Topology the caller has (of f.size() vertices; InvalidInput otherwise).
[[nodiscard]] UCriticalPoints count_critical_points(const Topology& topo, const Eigen::VectorXd& f);

} // namespace ramus::geometry
