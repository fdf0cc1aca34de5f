#pragma once
// One entry point for every supported mesh format. The format comes from the extension
// (.obj .ply .stl .off .gltf .glb .vtk, case-insensitive); files with another or no extension are
// recognised by their first bytes. The mesh is returned as stored in the file (STL corners welded
// where bit-identical, since STL has no connectivity); call clean_mesh (geometry/mesh/clean.h)
// before computing on it.
#include "geometry/mesh/mesh.h"

#include <filesystem>

namespace ramus::geometry {

enum class MeshFormat { obj, ply, stl, off, gltf, glb, vtk, unknown };

/// The format `path` is read as: by extension, else by content (reads the first bytes).
MeshFormat detect_mesh_format(const std::filesystem::path& path);

/// Reads any supported mesh file. Throws IoError (missing, empty, truncated, malformed,
/// unsupported format) or InvalidInput (no triangles, non-finite coordinates, indices out of
/// range, absurd element counts); each message is one line naming the file.
Mesh read_mesh(const std::filesystem::path& path);

} // namespace ramus::geometry
