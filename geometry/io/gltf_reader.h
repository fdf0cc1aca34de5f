#pragma once
// glTF 2.0 reader (.gltf with external or embedded buffers, and binary .glb), via tinygltf.
// Every triangle primitive (mode TRIANGLES, indexed or not) of every mesh instance in the default
// scene (else scene 0, else every mesh once) is appended with its node's world transform applied;
// transforms with negative determinant reverse the winding, as the specification says. Other
// primitive modes (points, lines, strips, fans) are skipped. Scalar custom attributes "_NAME"
// become the vertex field "name" (lower case) when every appended primitive has them, so the
// "_U"/"_GEODESIC"/"_FEATURE" attributes write_glb emits read back as "u"/"geodesic"/"feature".
// Primitives are not welded to each other.
#include "geometry/mesh/mesh.h"

#include <filesystem>
#include <string_view>

namespace ramus::geometry {

/// Reads a .gltf or .glb file (chosen by `binary`). Throws IoError (unreadable, malformed,
/// accessors outside their buffers, sparse accessors) or InvalidInput (no triangles,
/// non-finite positions, indices out of range).
Mesh read_gltf(const std::filesystem::path& path, bool binary);

/// The same from bytes in memory (`name` names them in errors); external buffers are not
/// resolved (only data URIs and the GLB binary chunk), as for a file without its folder.
Mesh parse_gltf(std::string_view bytes, bool binary, std::string_view name);

} // namespace ramus::geometry
