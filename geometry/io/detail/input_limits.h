#pragma once
// Limits on what a mesh file may make the readers build, so that a small hostile file cannot
// grow into gigabytes or hours (glTF instancing multiplies a mesh by its node paths; a fan of one
// huge polygon gives one vertex a valence the later stages are not built for). Each limit is far
// above real vessel data (CT/micro-CT trees have 1-5 million triangles, capped inlets a few
// hundred corners) and is named in the error it raises.
#include <cstdint>

namespace ramus::geometry::io_detail {

/// Corners of one polygon (OBJ, OFF, PLY, VTK faces are fan-triangulated).
inline constexpr std::int64_t kMaxPolygonCorners = 4096;
/// Vertices and triangles of one mesh after reading (glTF: after instancing).
inline constexpr std::int64_t kMaxVertices = std::int64_t{1} << 26;
inline constexpr std::int64_t kMaxTriangles = std::int64_t{1} << 27;
/// glTF node visits while walking the scene (a DAG of shared children is walked per path).
inline constexpr std::int64_t kMaxGltfNodeVisits = std::int64_t{1} << 20;

} // namespace ramus::geometry::io_detail
