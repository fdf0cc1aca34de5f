#pragma once
// End-points and branch points from the U coordinate (paper Section 4.1).
//
// For every vertex v_i the ordered one-ring v_0..v_n is walked and the signs of
// d_ji = U(v_j) − U(v_i) are read cyclically: all negative → U has a local maximum → vessel
// end-point; four or more sign regions → a saddle of U → branch location. Equal values are
// ordered by vertex index (symbolic perturbation), so every d_ji has a sign. Boundary vertices
// (open fans, e.g. on a clipped vessel end) can be maxima, never saddles.
//
// Real meshes give several saddles (and, with noise, several maxima) per junction or tip, so
// both kinds are clustered: features closer than a radius scaled by the local tube size are
// merged, and one vertex represents each cluster (for branch points the saddle nearest the
// cluster centroid, for end-points the highest U). The local tube size at a feature is 1/κ, κ the
// 10th percentile over its neighbourhood of the larger absolute principal curvature
// (Rusinkiewicz 2004, geometry/curvature): around a tube of radius ρ, and in a junction's crotch,
// that is 1/ρ; the low percentile lets the widest tube at a junction (the parent) set the size.
// Planar vertices (|κ| < 4 / bounding-box diagonal: a flat cap's disc) are skipped, and the
// neighbourhood is doubled (up to 16×) until a quarter of it is tube wall.
//
// Filters before and after clustering:
//  - next to the source (U below source_exclusion radii) nothing is a feature;
//  - open boundaries (clipped vessel ends): the maxima on one boundary loop are one end-point,
//    maxima on two different loops never merge (branches clipped side by side are two ends);
//    the loop through the source (U's minimum) is the root's end and gives no end-point; a
//    saddle cluster represented by a saddle within rim_exclusion radii of a boundary vertex is
//    the rim's (an oblique clip, noise along the rim), not a branch point;
//  - a maximum off the boundary within reach of a saddle, less than pair_persistence radii
//    above it, is one of a cancelling pair U's noise creates: the pair is dropped (least
//    persistent pairs first, each feature in one pair).
//
// Input: a manifold triangle mesh (#V×3, #F×3) and U (#V, finite where defined; +inf marks
// vertices of other components and is ignored).
#include "geometry/mesh/mesh.h"
#include "geometry/mesh/topology.h"

#include <Eigen/Core>
#include <vector>

namespace ramus::geometry {

struct UFeatureOptions {
    /// Features of one kind closer than cluster_radius × local tube radius are merged.
    double cluster_radius = 1.5;
    /// The tube size is taken over vertices within this many mean edge lengths.
    double curvature_neighbourhood = 4.0;
    /// Features with U − min U below this × local tube radius are dropped: that close to the
    /// source U cannot have passed a junction or tip (an open root loop makes a spurious
    /// maximum/saddle pair on its far side).
    double source_exclusion = 2.0;
    /// Saddles nearer to a boundary vertex than this × local tube radius are dropped: an open
    /// rim (oblique clip, noise along it) makes saddles next to it, a junction lies farther.
    double rim_exclusion = 0.5;
    /// A maximum and a saddle within reach cancel when U rises less than this × the local tube
    /// radius between them: noise and split tips rise a fraction of a radius, a short side
    /// branch its length.
    double pair_persistence = 1.0;
};

struct UFeatures {
    /// Cluster representatives: vertex indices, sorted ascending.
    std::vector<int> endpoints;
    std::vector<int> branch_points;
    /// Every raw local maximum / saddle before filtering and clustering (sorted).
    std::vector<int> maxima;
    std::vector<int> saddles;
};

/// Features of U on `mesh`. Throws InvalidInput if U's length differs from #V or the mesh is
/// empty or has bad indices.
[[nodiscard]] UFeatures extract_u_features(const Mesh& mesh, const Eigen::VectorXd& U,
                                           const UFeatureOptions& options = {});
/// The same with the tube-size curvature given: per vertex max(|κ_min|, |κ_max|) of
/// compute_curvature(mesh.V, mesh.F) (UCoordinateSolver::principal_curvature() holds it), so a
/// caller that has the curvature does not estimate it again (~0.8 s at 878k triangles). Throws
/// InvalidInput also when its length differs from #V.
[[nodiscard]] UFeatures extract_u_features(const Mesh& mesh, const Eigen::VectorXd& U,
                                           const Eigen::VectorXd& principal_curvature,
                                           const UFeatureOptions& options = {});
/// The same on the mesh's Topology, built by the caller (parameterize shares one between the
/// features, the critical points and the vessel tree). Throws InvalidInput also when `topo` is
/// not of mesh.F's size.
[[nodiscard]] UFeatures extract_u_features(const Mesh& mesh, const Topology& topo,
                                           const Eigen::VectorXd& U,
                                           const Eigen::VectorXd& principal_curvature,
                                           const UFeatureOptions& options = {});

} // namespace ramus::geometry
