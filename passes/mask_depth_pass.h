#pragma once
// Mask/depth raster pass: DESIGN.md frame step 1.
//
// Reads:  mesh vertices (vertex: MeshVertex, engine/scene/gpu_mesh.h), indices (index, uint32)
// Writes: normal     (colour attachment, RGBA16F: view-space unit normal facing the camera,
//                     alpha 1 on the surface, 0 background)
//         depth      (colour attachment, R32_SFLOAT: linear view depth > 0; 0 background)
//         attribute  (colour attachment, R32_SFLOAT: interpolated per-vertex attribute; 0
//                     background)
//         depth_buffer (depth attachment, D32_SFLOAT, cleared to 1; LESS test)
// All frame-relative transients of the graph. Queue: graphics. Shaders: mesh.vert, mesh.frag.
// No culling (open tubes show their inside); no multisampling, so the result is deterministic.
#include "engine/graph/render_graph.h"
#include "engine/scene/orbit_camera.h"
#include "engine/vulkan/pipeline.h"

namespace ramus::engine {
class Context;
class GpuMesh;
} // namespace ramus::engine

namespace ramus::passes {

inline constexpr VkFormat kNormalFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
inline constexpr VkFormat kLinearDepthFormat = VK_FORMAT_R32_SFLOAT;
inline constexpr VkFormat kAttributeFormat = VK_FORMAT_R32_SFLOAT;
inline constexpr VkFormat kDepthBufferFormat = VK_FORMAT_D32_SFLOAT;

/// The pipeline, created once per Context; must outlive the graphs that use it.
class MaskDepthKernels {
public:
    explicit MaskDepthKernels(engine::Context& context);
    const engine::Pipeline& pipeline() const noexcept { return pipeline_; }

private:
    engine::Pipeline pipeline_;
};

struct MaskDepthInputs {
    const engine::GpuMesh* mesh = nullptr; ///< must outlive the graph's executions
    engine::BufferHandle vertices;         ///< the mesh's vertex buffer imported into the graph
    engine::BufferHandle indices;          ///< the mesh's index buffer imported into the graph
};

struct MaskDepthParams {
    engine::CameraMatrices camera;
};

struct MaskDepthOutputs {
    engine::ImageHandle normal;
    engine::ImageHandle depth;
    engine::ImageHandle attribute;
    engine::ImageHandle depth_buffer;
};

/// Imports a GpuMesh's buffers as "<name>.vertices" / "<name>.indices" (read-only, uploaded
/// before the frame).
MaskDepthInputs import_mesh(engine::RenderGraph& graph, const engine::GpuMesh& mesh,
                            const std::string& name = "mesh");

/// Declares the raster pass "mask_depth" and its four targets ("normal", "depth", "attribute",
/// "depth_buffer"). Throws engine::Error when inputs.mesh is null.
MaskDepthOutputs add_mask_depth_pass(engine::RenderGraph& graph, const MaskDepthKernels& kernels,
                                     const MaskDepthParams& params, const MaskDepthInputs& inputs);

} // namespace ramus::passes
