#pragma once
// Mask/depth raster pass: DESIGN.md frame step 1.
//
// Reads:  mesh vertices (vertex binding 0: MeshVertex, engine/scene/gpu_mesh.h), indices (index,
//         uint32), optionally scalar (vertex binding 1: one float per vertex,
//         upload_vertex_scalar)
// Writes: normal     (colour attachment, R16G16_SNORM: view-space unit normal facing the camera,
//                     octahedral, shaders/common/normal_encoding.glsl; undefined background)
//         depth      (colour attachment, R32_SFLOAT: linear view depth > 0; 0 background: the
//                     coverage every later pass tests)
//         attribute  (colour attachment, R32_SFLOAT: interpolated per-vertex attribute; 0
//                     background)
//         scalar     (colour attachment, R32_SFLOAT: interpolated per-vertex scalar, or flat with
//                     MaskDepthInputs::flat_scalar; 0 background; only when a scalar is given)
//         depth_buffer (depth attachment, D32_SFLOAT, cleared to 1; LESS test)
// All frame-relative transients of the graph. Queue: graphics. Shaders: mesh.{vert,frag}, with a
// scalar mesh_scalar.{vert,frag} or mesh_scalar_flat.{vert,frag} (one raster feeds the
// composite's scalar: no second pass).
// No culling (open tubes show their inside); no multisampling, so the result is deterministic.
#include "engine/graph/render_graph.h"
#include "engine/scene/orbit_camera.h"
#include "engine/vulkan/buffer.h"
#include "engine/vulkan/pipeline.h"

#include <cstdint>
#include <span>
#include <string>

#include <glm/glm.hpp>

namespace ramus::engine {
class Context;
class GpuMesh;
} // namespace ramus::engine

namespace ramus::passes {

/// The view-space normal, octahedral in two channels (shaders/common/normal_encoding.glsl);
/// coverage is the linear depth's (> 0 on the surface, 0 background).
inline constexpr VkFormat kNormalFormat = VK_FORMAT_R16G16_SNORM;
inline constexpr VkFormat kLinearDepthFormat = VK_FORMAT_R32_SFLOAT;
inline constexpr VkFormat kAttributeFormat = VK_FORMAT_R32_SFLOAT;
inline constexpr VkFormat kScalarFormat = VK_FORMAT_R32_SFLOAT;
inline constexpr VkFormat kDepthBufferFormat = VK_FORMAT_D32_SFLOAT;

/// A normal read back from the kNormalFormat target (its two SNORM16 values) as a unit vector:
/// the host's twin of normal_decode in shaders/common/normal_encoding.glsl.
glm::vec3 decode_view_normal(std::int16_t x, std::int16_t y);

/// The pipelines (without and with the scalar), created once per Context; must outlive the
/// graphs that use them.
class MaskDepthKernels {
public:
    explicit MaskDepthKernels(engine::Context& context);
    const engine::Pipeline& pipeline() const noexcept { return pipeline_; }
    const engine::Pipeline& scalar_pipeline() const noexcept { return scalar_pipeline_; }
    /// The scalar not interpolated (categorical ids: the `branches` style).
    const engine::Pipeline& flat_scalar_pipeline() const noexcept { return flat_scalar_pipeline_; }

private:
    engine::Pipeline pipeline_, scalar_pipeline_, flat_scalar_pipeline_;
};

struct MaskDepthInputs {
    const engine::GpuMesh* mesh = nullptr; ///< must outlive the graph's executions
    engine::BufferHandle vertices;         ///< the mesh's vertex buffer imported into the graph
    engine::BufferHandle indices;          ///< the mesh's index buffer imported into the graph
    /// Optional: one float per vertex (upload_vertex_scalar) imported into the graph; when valid
    /// the pass also writes the "scalar" target.
    engine::BufferHandle scalar;
    /// The scalar is categorical (ids): each triangle takes its provoking vertex's value.
    bool flat_scalar = false;
};

struct MaskDepthParams {
    engine::CameraMatrices camera;
};

struct MaskDepthOutputs {
    engine::ImageHandle normal;
    engine::ImageHandle depth;
    engine::ImageHandle attribute;
    engine::ImageHandle scalar; ///< invalid when MaskDepthInputs::scalar was not given
    engine::ImageHandle depth_buffer;
};

/// A vertex buffer of one float per vertex (MaskDepthInputs::scalar). Throws engine::Error when
/// values is empty.
engine::Buffer upload_vertex_scalar(engine::Context& context, std::span<const float> values);

/// Imports a scalar buffer (upload_vertex_scalar) as `name` (read-only, uploaded before the
/// frame). Not "scalar": graph names are shared by images and buffers, and that is the target's.
engine::BufferHandle import_vertex_scalar(engine::RenderGraph& graph, const engine::Buffer& scalar,
                                          const std::string& name = "mesh.scalar");

/// Imports a GpuMesh's buffers as "<name>.vertices" / "<name>.indices" (read-only, uploaded
/// before the frame).
MaskDepthInputs import_mesh(engine::RenderGraph& graph, const engine::GpuMesh& mesh,
                            const std::string& name = "mesh");

/// Declares the raster pass "mask_depth" and its targets ("normal", "depth", "attribute", with a
/// scalar "scalar", and "depth_buffer"). Throws engine::Error when inputs.mesh is null; recording
/// throws when the scalar buffer holds fewer floats than the mesh has vertices.
MaskDepthOutputs add_mask_depth_pass(engine::RenderGraph& graph, const MaskDepthKernels& kernels,
                                     const MaskDepthParams& params, const MaskDepthInputs& inputs);

} // namespace ramus::passes
