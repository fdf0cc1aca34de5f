#pragma once
// A geometry::Mesh as the frame draws it: float positions, outward area-weighted vertex normals,
// one attribute (U), 32-bit indices, and the per-vertex scalar of the `scalar` style.
#include "engine/scene/gpu_mesh.h"
#include "geometry/mesh/mesh.h"
#include "passes/frame/style_settings.h"

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace ramus::frame {

/// Area-weighted vertex normals (#V×3, unit length; (0,0,0) for vertices of only degenerate
/// triangles): the sum over incident triangles of (b−a)×(c−a), normalized.
Eigen::MatrixX3d area_weighted_normals(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);

/// The GPU vertices of a mesh. attribute_field names a vertex field used as the attribute
/// (empty: "u" when present, else 0). Normals are area-weighted and point outwards: they are
/// flipped when the capped volume is negative (inward-wound meshes, e.g. several VMTK/Gmsh
/// surfaces), so the contour geometry is extruded away from the surface (paper Fig. 13).
/// Throws std::invalid_argument for an unknown field.
std::vector<engine::MeshVertex> mesh_vertices(const geometry::Mesh& mesh,
                                              const std::string& attribute_field = {});
/// F as 32-bit indices (throws std::invalid_argument for negative indices).
std::vector<std::uint32_t> mesh_indices(const geometry::Mesh& mesh);

/// Uploads a mesh (throws engine::Error for an empty mesh).
engine::GpuMesh upload_mesh(engine::Context& context, const geometry::Mesh& mesh,
                            const std::string& attribute_field = {});

/// The per-vertex scalar of the `scalar` style (--scalar NAME|FILE): a vertex field of the mesh,
/// or a text file of one value per vertex; empty: the first vertex field other than "u" and
/// "feature" (in name order, e.g. "geodesic" of a `ramus param` PLY), else
/// "u", else zeros. Throws std::invalid_argument for an unknown field, an unreadable file or a
/// wrong count.
std::vector<float> resolve_vertex_scalar(const geometry::Mesh& mesh, const std::string& spec);

/// The scalar spec a style reads: the `branches` style colours by the vessel tree's branch ids
/// (the "branch" field; it takes the frame's one scalar), every other style settings.scalar.
std::string style_scalar_spec(const StyleSettings& settings);

} // namespace ramus::frame
