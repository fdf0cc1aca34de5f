#pragma once
// Legacy VTK reader (.vtk, "DATASET POLYDATA", ASCII or BINARY = big endian), enough to read back
// what write_vtk writes and typical ParaView/VMTK surface exports: POINTS (float/double/int
// types), POLYGONS (legacy "n i0 i1 ..." cells, fan-triangulated; TRIANGLE_STRIPS are
// converted), POINT_DATA SCALARS (1 component) and FIELD arrays (1 component) as vertex fields.
// VERTICES and LINES cells, vectors, normals and cell data are skipped.
#include "geometry/mesh/mesh.h"

#include <filesystem>
#include <string_view>

namespace ramus::geometry {

/// Reads a legacy VTK POLYDATA file. Throws IoError (unreadable, truncated, malformed, other
/// dataset types, VTK 5.1 OFFSETS/CONNECTIVITY cells) or InvalidInput (no triangles, index out of
/// range, non-finite coordinates).
Mesh read_vtk(const std::filesystem::path& path);

/// Parses legacy VTK bytes already in memory; `name` appears in error messages.
Mesh parse_vtk(std::string_view bytes, std::string_view name);

} // namespace ramus::geometry
