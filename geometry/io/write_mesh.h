#pragma once
// Mesh writers, chiefly for `ramus param` outputs (DESIGN.md, "param outputs"). The per-vertex
// outputs travel in Mesh::vertex_fields under the names below; `with_param_fields` puts G, U and
// the feature flags there. Every writer writes the mesh as given (call it on the cleaned mesh the
// fields were computed on, so positions and fields belong together).
//
// Formats, chosen by extension in write_mesh:
//  .ply  binary little endian (ascii with WriteOptions::ascii): vertex `float x, y, z`, then
//        `float geodesic`, `float u`, `uchar feature`, `int branch`, `float branch_u` when
//        present (in that order), faces `list uchar int vertex_indices`. With extra_fields,
//        other fields follow as float.
//  .vtk  legacy VTK POLYDATA (BINARY big endian, or ASCII) with POINT_DATA SCALARS arrays
//        geodesic (float), u (float), feature (unsigned_char), branch (int), branch_u (float)
//        for ParaView.
//  .glb  glTF 2.0 binary: POSITION, indices (uint32), TEXCOORD_0 = (U, G), and the custom
//        attributes _U, _GEODESIC, _FEATURE, _BRANCH, _BRANCH_U (float scalars).
//  .obj  `v` positions, `vt` = (u, geodesic) per vertex with faces `f a/a b/b c/c`, and a
//        "# ramus: vt = (u, geodesic)" comment so read_obj names the fields again. No feature.
//  .off  positions and triangles only.   .stl  binary STL, positions only (a triangle soup).
#include "geometry/mesh/mesh.h"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace ramus::geometry {

inline constexpr const char* kGeodesicField = "geodesic"; ///< G, heat-method geodesic distance
inline constexpr const char* kUField = "u";               ///< U, the paper's first coordinate
inline constexpr const char* kFeatureField = "feature";   ///< a Feature value per vertex
inline constexpr const char* kBranchField = "branch";     ///< vessel-tree branch id (−1: none)
inline constexpr const char* kBranchUField = "branch_u";  ///< arc length along the branch

/// Per-vertex feature flags of `ramus param` (DESIGN.md): stored as uchar in PLY.
enum class Feature : std::uint8_t { none = 0, end_point = 1, branch_point = 2, root = 3 };

/// Optional param outputs, each either empty (not written) or of length #V.
struct ParamFields {
    Eigen::VectorXd geodesic;          ///< G
    Eigen::VectorXd u;                 ///< U
    std::vector<std::uint8_t> feature; ///< Feature values 0..3
    Eigen::VectorXi branch;            ///< vessel-tree branch ids (geometry/features/vessel_tree.h)
    Eigen::VectorXd branch_u;          ///< arc length from the branch's start
};

struct WriteOptions {
    bool ascii = false;        ///< PLY/VTK: text instead of binary
    bool extra_fields = false; ///< PLY/VTK/GLB: also write fields other than geodesic/u/feature
};

/// Returns `mesh` with the non-empty members of `fields` stored as vertex fields
/// (kGeodesicField, kUField, kFeatureField). Throws InvalidInput when a length is not #V.
Mesh with_param_fields(Mesh mesh, const ParamFields& fields);

/// Writes by extension (.ply .vtk .glb .obj .off .stl). Throws IoError (cannot write, unknown
/// extension) or InvalidInput (field of the wrong length, mesh with more than 2^31 elements, a
/// coordinate or field beyond float32 for .ply .vtk .glb .stl).
void write_mesh(const std::filesystem::path& path, const Mesh& mesh,
                const WriteOptions& options = {});

/// write_mesh(path, with_param_fields(mesh, fields), options).
void write_param_mesh(const std::filesystem::path& path, const Mesh& mesh,
                      const ParamFields& fields, const WriteOptions& options = {});

void write_ply(const std::filesystem::path& path, const Mesh& mesh,
               const WriteOptions& options = {});
void write_vtk(const std::filesystem::path& path, const Mesh& mesh,
               const WriteOptions& options = {});
void write_glb(const std::filesystem::path& path, const Mesh& mesh,
               const WriteOptions& options = {});
void write_obj(const std::filesystem::path& path, const Mesh& mesh);
void write_off(const std::filesystem::path& path, const Mesh& mesh);
void write_stl(const std::filesystem::path& path, const Mesh& mesh);

} // namespace ramus::geometry
