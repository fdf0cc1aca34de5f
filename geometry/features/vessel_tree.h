#pragma once
// The vessel tree from U (the paper's outlook, Sec. 6): U's level sets split into one component
// per vessel at each cross-section, so the tree of U's superlevel-set components — the join tree
// of U swept from its maxima down to the source — is the vessel tree. No centre lines are needed
// first, and open, capped and closed meshes are handled alike.
//
// Sweep: vertices in decreasing U (ties by index, the symbolic perturbation of
// u_critical_points.h) join their processed neighbours' components (union-find). A vertex with
// none starts a component: a maximum, a candidate end. A vertex joining two or more components is
// a merge: the component whose maximum is highest lives on (the elder rule), each younger one
// dies there with persistence U(its maximum) − U(merge vertex). Real meshes give U small wiggles
// (noise maxima, split tips, a saccular aneurysm's sac): a younger component is a branch only
// when its persistence reaches persistence_radii × the local vessel radius — the larger of the
// radius at the merge (median 1/κ over its one-ring) and the young component's own mean 1/κ, κ
// the larger absolute principal curvature: a tube's 1/r — or when its maximum lies on a boundary
// loop of its own (a clipped end, however short the stub the clip left); else it is absorbed
// into the elder's branch. A merge with at
// least one branch is a junction; the components left at the end meet at their roots.
//
// Branches are the surface patches swept between two nodes: each vertex belongs to the branch its
// component was growing when the sweep reached it (patches left in pieces by the union are
// rejoined to the neighbouring branch they touch most). Centre lines: a branch's U range cut into
// slices slice_radii × its median radius thick; at each slice's centre value the level set of U
// on the branch's faces is a cross-section curve, whose length-weighted centroid is a centre-line
// point and whose mean distance to it the radius there (curves that run into an open rim are
// arcs, not cross-sections, and are left out). The polyline runs from the
// branch's start node (root: the source set's centroid or the root vertex; junction: the last
// centre-line point of the branch below it) to its end node (an end: the maximum's vertex, the
// apex of a rounded tip or the centre of a flat cap). branch_u is the arc length along the centre
// line at each vertex's U (0 at the branch's start, its length at its end).
#include "geometry/io/polyline_writer.h"
#include "geometry/mesh/mesh.h"
#include "geometry/mesh/topology.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace ramus::geometry {

struct VesselTreeOptions {
    /// A young component is a branch when its U rises at least this many local radii above the
    /// merge (a side branch's length; noise and an aneurysm's sac rise a radius or less).
    double persistence_radii = 2.0;
    /// Centre-line slice thickness in median radii of the branch.
    double slice_radii = 0.5;
    /// Radius statistics leave out the centre line within this many radii of a junction (the
    /// cross-sections there span two vessels).
    double junction_margin_radii = 1.0;
};

enum class VesselNodeKind { root, junction, end };
const char* to_string(VesselNodeKind kind);

struct VesselNode {
    VesselNodeKind kind = VesselNodeKind::end;
    int vertex = -1;                                    ///< root / merge / maximum vertex
    Eigen::Vector3d position = Eigen::Vector3d::Zero(); ///< on the centre line
};

struct VesselBranch {
    int from = -1, to = -1; ///< node ids, directed away from the root
    double length = 0.0;    ///< along the centre line
    double radius_mean = 0.0, radius_min = 0.0, radius_max = 0.0;
    double tortuosity = 1.0;                 ///< length / chord (1 for a straight branch)
    int vertex_count = 0;                    ///< vertices of its surface patch
    std::vector<Eigen::Vector3d> centerline; ///< from the start node to the end node
    std::vector<double> centerline_radius;   ///< per centre-line point (the nodes' included)
};

struct VesselTree {
    /// Roots first (one per component with a root), then junctions and ends in sweep order.
    std::vector<VesselNode> nodes;
    /// In breadth-first order from the roots: a branch's parent comes before it.
    std::vector<VesselBranch> branches;
    /// Per vertex: its branch id, −1 where U is not finite (unreached).
    Eigen::VectorXi branch;
    /// Per vertex: arc length from its branch's start (NaN where branch is −1).
    Eigen::VectorXd branch_u;

    [[nodiscard]] int count(VesselNodeKind kind) const;
};

/// The tree of `mesh` (cleaned, manifold) from U. `roots`: one root vertex per component to
/// start from (Parameterization::roots), `source_set`: the primary root's loop or cap (may be
/// empty), `principal_curvature`: per vertex max(|κ_min|, |κ_max|)
/// (UCoordinateSolver::principal_curvature()). Throws InvalidInput for mismatched sizes, bad
/// indices or options.
[[nodiscard]] VesselTree extract_vessel_tree(const Mesh& mesh, const Eigen::VectorXd& U,
                                             const std::vector<int>& roots,
                                             const std::vector<int>& source_set,
                                             const Eigen::VectorXd& principal_curvature,
                                             const VesselTreeOptions& options = {});
/// The same on the mesh's Topology, built by the caller (InvalidInput when it is not of
/// mesh.F's size).
[[nodiscard]] VesselTree extract_vessel_tree(const Mesh& mesh, const Topology& topo,
                                             const Eigen::VectorXd& U,
                                             const std::vector<int>& roots,
                                             const std::vector<int>& source_set,
                                             const Eigen::VectorXd& principal_curvature,
                                             const VesselTreeOptions& options = {});

/// The branches' centre lines as polylines for write_polylines_vtk: one per branch, its radius
/// per point, id = branch id (what `ramus param --centerlines` writes).
[[nodiscard]] std::vector<RadiusPolyline> centerline_polylines(const VesselTree& tree);

} // namespace ramus::geometry
