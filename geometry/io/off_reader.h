#pragma once
// OFF reader (Geomview object file format): the "OFF" keyword (with optional C/N/ST prefixes:
// colours, normals and texture coordinates after each vertex are ignored), counts
// "#vertices #faces #edges", then one vertex per line and one face per line
// ("n i0 ... in-1 [colour]", polygons fan-triangulated). '#' starts a comment.
#include "geometry/mesh/mesh.h"

#include <filesystem>
#include <string_view>

namespace ramus::geometry {

/// Reads an OFF file. Throws IoError (unreadable, truncated, malformed) or InvalidInput
/// (no triangles, index out of range, non-finite coordinates, counts larger than the file).
Mesh read_off(const std::filesystem::path& path);

/// Parses OFF text already in memory; `name` appears in error messages.
Mesh parse_off(std::string_view text, std::string_view name);

} // namespace ramus::geometry
