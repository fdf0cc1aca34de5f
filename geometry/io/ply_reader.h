#pragma once
// PLY reader (Turk's polygon file format): ascii, binary_little_endian and binary_big_endian;
// any scalar property type (char/int8 ... double/float64); faces as a list property
// "vertex_indices" or "vertex_index" (any count and index type), polygons fan-triangulated.
// Every scalar vertex property other than x, y, z is kept as a vertex field of that name (so
// `geodesic`, `u`, `feature`, normals and colours survive). Other elements are skipped.
// Element counts are checked against the bytes left in the file before anything is allocated.
#include "geometry/mesh/mesh.h"

#include <filesystem>
#include <string_view>

namespace ramus::geometry {

/// Reads a PLY file. Throws IoError (unreadable, malformed header, truncated body) or
/// InvalidInput (no triangles, index out of range, non-finite coordinate, absurd counts).
Mesh read_ply(const std::filesystem::path& path);

/// Parses PLY bytes already in memory; `name` appears in error messages.
Mesh parse_ply(std::string_view bytes, std::string_view name);

} // namespace ramus::geometry
