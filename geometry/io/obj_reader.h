#pragma once
// Wavefront OBJ reader: `v` positions and `f` faces (polygons fan-triangulated; index forms
// v, v/vt, v//vn, v/vt/vn; negative indices count back from the last vertex read). Texture
// coordinates become the vertex fields "tex_u"/"tex_v" when every corner of each vertex uses
// the same `vt`; a "# ramus: vt = (a, b)" comment (written by write_obj) names them a and b
// instead. Lines, points, normals, groups and materials are ignored.
#include "geometry/mesh/mesh.h"

#include <filesystem>
#include <string_view>

namespace ramus::geometry {

/// Reads an OBJ file. Throws IoError (unreadable/malformed, naming file and line) or
/// InvalidInput (no triangles, index 0 or out of range, non-finite coordinate).
Mesh read_obj(const std::filesystem::path& path);

/// Parses OBJ text already in memory; `name` appears in error messages.
Mesh parse_obj(std::string_view text, std::string_view name);

} // namespace ramus::geometry
