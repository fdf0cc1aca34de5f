#pragma once
// STL reader, ascii and binary. Binary is recognised by size consistency (84 + 50·n bytes for the
// n the header states), not by the "solid" prefix, which many binary exporters also write.
// STL is a triangle soup: corners with bit-identical coordinates are welded here (first
// appearance order), so the result has connectivity; near-duplicates are left to clean_mesh.
#include "geometry/mesh/mesh.h"

#include <filesystem>
#include <string_view>

namespace ramus::geometry {

/// Reads an STL file. Throws IoError (unreadable, truncated, malformed) or InvalidInput
/// (no triangles, non-finite coordinates).
Mesh read_stl(const std::filesystem::path& path);

/// Parses STL bytes already in memory; `name` appears in error messages.
Mesh parse_stl(std::string_view bytes, std::string_view name);

} // namespace ramus::geometry
