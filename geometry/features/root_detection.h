#pragma once
// Automatic end-points and root of a tree-like mesh (paper Section 3, "Object-space: Root-point").
//
// 1. Thin the mesh by mesh contraction (Au et al. 2008, geometry/skeleton/mesh_contraction.h).
// 2. Sphere test on the contracted points p_i: gather the contracted points within r = k·ē
//    (ē the mean edge length of the contracted mesh, k = 3) with a k-d tree (nanoflann);
//    n_i = (the farthest of them) − p_i; p_i is an end-point candidate when every gathered point
//    lies in the half space {q : (q − p_i)·n_i ≥ −τ·r} (τ a small tolerance for the points that
//    collapsed onto p_i itself).
//    Each merged tip point must pass the same test again at 2r, 3r and at twice the local tube
//    radius (multi-scale check against under-contracted junction spurs and domes).
// 3. Candidates are merged into one end-point per tip: connected components of candidate
//    vertices on the mesh, joined further when their contracted points lie within r of each
//    other (r is the test's own scale: two candidate sets closer than one test ball see the same
//    tip). The end-point is represented by the original-mesh vertex on the tip's axis (the
//    vertex maximizing its offset along the tip direction minus its distance from the axis).
// 4. Root = the end-point of minimal absolute mean curvature — the widest vessel end (paper).
//    For a rounded end the curvature is measured on the original surface: the cotangent mean
//    curvature (L·x)·n / (2·A) (Meyer et al. 2003), area-weighted over the vertices within 1.5
//    tube radii of it. A rim end (below) bounds a tube of its rim radius R: 1/(2R), the mean
//    curvature of that tube (so with rim ends only, the root is the end of largest rim radius,
//    the inlet convention of vessel toolkits).
//
// Rim ends: clipped vessel ends, where the sphere test on the contracted mesh is not reliable
// (a wide inlet with side branches right behind it, or a short wide stub, contracts to a
// junction, not to a tip):
//  - open meshes: each boundary loop is an end-point (kind loop), represented by the loop vertex
//    nearest the loop centroid;
//  - closed meshes: each flat cap (a planar disc with a sharp rim, as SimVascular closes its
//    inlets and outlets, geometry/features/flat_caps.h) is an end-point (kind flat_cap),
//    represented by the cap vertex nearest the rim centroid.
//  Sphere-test clusters whose contracted points lie within 2r of a rim end's vertices are that
//  end and are dropped.
//
// Input: a triangle mesh (any orientation; several components and boundaries are fine). Lengths
// in the mesh's units; every radius is relative to the mesh (edge lengths, bounding box).
#include "geometry/features/flat_caps.h"
#include "geometry/mesh/mesh.h"
#include "geometry/mesh/topology.h"
#include "geometry/skeleton/mesh_contraction.h"

#include <Eigen/Core>
#include <vector>

namespace ramus::geometry {

/// cap: a rounded end found by the sphere test; loop: a boundary loop; flat_cap: a planar cap.
enum class EndpointKind { cap, loop, flat_cap };

struct Endpoint {
    /// Representative vertex of the input mesh, and its position.
    int vertex = -1;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    EndpointKind kind = EndpointKind::cap;
    /// Loop / flat cap: mean distance of the rim vertices from the rim centroid. Cap: a rough
    /// tube radius (mean distance between original and contracted points near the tip;
    /// retraction inflates it).
    double radius = 0.0;
    /// Absolute mean curvature (1/length) the root is chosen by: cap: averaged over the surface
    /// near it; loop / flat cap: 1/(2·radius).
    double mean_curvature = 0.0;
    /// Cap: number of sphere-test candidate vertices merged into it. Loop / flat cap: rim vertex
    /// count.
    int support = 0;
    /// Loop: the loop's vertices (in order); flat cap: every vertex of the cap, rim included
    /// (sorted); cap: empty (a rounded end has no edge of its own). The end as a heat source.
    std::vector<int> vertices;
};

/// Root detection on a simplified proxy (geometry/mesh/simplify.h) for large meshes: the
/// contraction and the sphere test run on the proxy, whose vertices are input vertices; the rim
/// ends (loops, flat caps), the representatives' curvature and the root choice stay on the input.
struct RootProxyOptions {
    /// Meshes with at least this many triangles use the proxy (0: never; 1: always). Forced on
    /// every real vessel mesh (root_detection_test) it finds the same ends and root, and the
    /// whole detection takes 609 → 297 ms on the cerebral tree (81k triangles), 331 → 55 ms on
    /// the aortic arch (41k). Below 50k it is not used: fertility (46k, not a vessel) loses an
    /// end on its proxy, and octopus (34k) fails u_real_test's U checks from the proxy's root.
    long min_triangles = 50000;
    /// The proxy's geometric error bound as a fraction of the mean vessel radius r̄ = 2|V|/A
    /// (geometry/mesh/mesh_scale.h): thin vessels keep their shape, wide smooth ones simplify.
    /// At 0.005 every real mesh of ../shared gives the ends and root of the full mesh
    /// (tests/geometry/root_detection_test.cpp); at 0.01 coronary_tree_closed loses one.
    double error_radii = 0.005;
};

struct RootDetectionOptions {
    ContractionOptions contraction{.system = ContractionSystem::implicit_flow};
    /// Sphere radius factor k: r = k·ē (paper: 3).
    double k = 3.0;
    /// τ: tolerance of the half-space test as a fraction of r.
    double half_space_tolerance = 0.05;
    /// Clusters with fewer candidate vertices are dropped.
    int min_cluster_size = 1;
    /// Each cluster's tip point must also pass the sphere test at radii 2r, 3r, ... up to
    /// (1 + verify_scales)·r. A real tip ends a curve at every scale; under-contracted patches
    /// at junction crotches and domes pass at r only.
    int verify_scales = 2;
    /// ... and at verify_radius × the tip's estimated tube radius (the mean distance between
    /// original and contracted points near it): a tip ends a branch longer than its width,
    /// the spurs contraction leaves at junctions do not.
    double verify_radius = 2.0;
    /// Mean curvature is averaged within this multiple of the end's estimated tube radius (at
    /// least 2 mean edge lengths): it must see the tube wall next to the end, not only the cap,
    /// which may be flat (SimVascular caps) whatever the vessel's width.
    double curvature_radius = 1.5;
    /// Threads for the sphere test (0: hardware concurrency, at most 8).
    int threads = 0;
    /// Flat-cap detection (closed meshes whose ends are planar caps).
    FlatCapOptions flat_caps;
    RootProxyOptions proxy;
};

/// Wall times in milliseconds.
struct RootDetectionTimings {
    double setup_ms = 0.0; ///< topology (edges, rings, boundary loops)
    double proxy_ms = 0.0; ///< simplifying the proxy (0 without one)
    double contraction_ms = 0.0;
    double sphere_query_ms = 0.0; ///< k-d tree and the per-vertex sphere tests
    /// Clusters, tips, representatives, multi-scale verification, loops, flat caps, root choice.
    double clustering_ms = 0.0;
    double sphere_test_ms = 0.0; ///< sphere_query_ms + clustering_ms
    double curvature_ms = 0.0;   ///< the end-points' mean curvature
    double total_ms = 0.0;
};

struct RootDetection {
    std::vector<Endpoint> endpoints;
    /// Index into endpoints of the root (−1 only when no end-point was found).
    int root = -1;
    /// The root's representative vertex (−1 when none).
    int root_vertex = -1;
    /// Per vertex: 1 where the sphere test flagged the contracted point as a candidate (with a
    /// proxy: that of the nearest proxy vertex; the same for `contracted`).
    std::vector<char> candidates;
    /// The contracted positions (#V×3).
    Eigen::MatrixX3d contracted;
    int contraction_iterations = 0;
    /// The sphere radius r used.
    double sphere_radius = 0.0;
    /// Flat caps found (each is an end-point of kind flat_cap).
    int flat_caps = 0;
    /// Triangles of the proxy the rounded ends were found on (0: the input itself), and the
    /// geometric deviation it reached (length units).
    long proxy_triangles = 0;
    double proxy_error = 0.0;
    RootDetectionTimings timings;
};

/// End-points and root of `mesh`. Throws InvalidInput for an empty/non-finite mesh or bad
/// options, SolverError if the contraction's factorization fails.
[[nodiscard]] RootDetection detect_root(const Mesh& mesh, const RootDetectionOptions& options = {});
/// The same with `mesh`'s Topology already built (parameterize has it: one Topology of a large
/// mesh less). `topology` must be Topology(mesh.F, mesh.V.rows()).
[[nodiscard]] RootDetection detect_root(const Mesh& mesh, const Topology& topology,
                                        const RootDetectionOptions& options = {});

} // namespace ramus::geometry
