#pragma once
// Analytic test surfaces with known geometry (distances, curvatures), triangulated with outward,
// counter-clockwise faces and no duplicate vertices. Lengths are in arbitrary units; every shape
// scales with its size parameters. Throw InvalidInput on non-positive sizes or too few segments.
#include "geometry/mesh/mesh.h"

#include <cstdint>

namespace ramus::geometry {

/// Icosahedron subdivided `subdivisions` times (1-to-4), vertices projected to the sphere of
/// `radius` about the origin: 10·4^s + 2 vertices, 20·4^s faces.
Mesh make_icosphere(double radius, int subdivisions);

/// Latitude/longitude sphere about the origin: poles at ±z, `segments` around (≥ 3), `rings`
/// latitude bands (≥ 2).
Mesh make_uv_sphere(double radius, int segments, int rings);

/// Cylinder of `radius` around the z axis, z ∈ [0, height]: `segments` around (≥ 3), `stacks`
/// bands along z (≥ 1). Open: two boundary loops (z = 0 and z = height). Capped: each end closed
/// by `cap_rings` concentric rings (≥ 1) ending in a centre vertex; the bottom centre is vertex
/// #V−2 and the top centre #V−1. Side vertex (i around, j along) is j·segments + i, at angle
/// 2πi/segments.
Mesh make_cylinder(double radius, double height, int segments, int stacks, bool capped,
                   int cap_rings = 1);

/// Torus about the z axis: tube centre circle of radius `major` in the xy plane, tube radius
/// `minor` < major; `major_segments` × `minor_segments` (≥ 3 each). Vertex (i, j) =
/// i·minor_segments
/// + j at (R + r cos v) cos u, (R + r cos v) sin u, r sin v with u = 2πi/major_segments,
/// v = 2πj/minor_segments (j = 0 is the outer equator).
Mesh make_torus(double major, double minor, int major_segments, int minor_segments);

/// Planar grid in z = 0 covering [0, width] × [0, height], nx × ny quads (≥ 1 each), each split
/// along alternating diagonals. Vertex (i, j) = j·(nx+1) + i. jitter ∈ [0, 0.4): interior vertices
/// moved by up to jitter·cell size in x and y (deterministic for a seed) — irregular meshes.
Mesh make_plane_patch(double width, double height, int nx, int ny, double jitter = 0.0,
                      std::uint32_t seed = 1);

/// A tube of `radius` bent in the xy plane. Centreline: a straight leg from (−leg, 0, 0) to the
/// origin along +x, then a circular arc of
/// radius `bend_radius` turning by `bend_angle` radians towards +y, then another straight leg of
/// length `leg`. `segments` around, centreline sampled at about the ring spacing 2πr/segments.
/// Side ring j (from the start) vertex i is j·segments + i. Capped: each end closed by a flat disk
/// of `cap_rings` concentric rings; the start cap centre is vertex #V−2, the end cap centre #V−1.
/// Open: the ends are boundary loops (ring 0 and the last ring).
Mesh make_bent_tube(double radius, double leg, double bend_radius, double bend_angle, int segments,
                    bool capped, int cap_rings = 3);

} // namespace ramus::geometry
