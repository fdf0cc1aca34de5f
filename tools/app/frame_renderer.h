#pragma once
// Frame composition for `ramus render` and `ramus demo`: a geometry::Mesh becomes a GpuMesh
// (float positions, area-weighted vertex normals, one attribute), and each frame is a render
// graph of mask/depth raster -> headlight shading -> readback into a host buffer, executed in one
// submission. Deterministic: no time-dependent input, no multisampling.
#include "engine/scene/gpu_mesh.h"
#include "engine/scene/orbit_camera.h"
#include "engine/vulkan/buffer.h"
#include "engine/vulkan/graph_backend.h"
#include "engine/vulkan/graph_timestamps.h"
#include "geometry/mesh/mesh.h"
#include "passes/composite_pass.h"
#include "passes/contour_pass.h"
#include "passes/jfa_pass.h"
#include "passes/mask_depth_pass.h"
#include "passes/shade_pass.h"
#include "passes/v_resolve_pass.h"
#include "tools/app/style_options.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ramus::app {

/// Area-weighted vertex normals (#V×3, unit length; (0,0,0) for vertices of only degenerate
/// triangles): the sum over incident triangles of (b−a)×(c−a), normalized.
Eigen::MatrixX3d area_weighted_normals(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);

/// The GPU vertices of a mesh. attribute_field names a vertex field used as the attribute
/// (empty: "u" when present, else 0). Throws std::invalid_argument for an unknown field.
std::vector<engine::MeshVertex> mesh_vertices(const geometry::Mesh& mesh,
                                              const std::string& attribute_field = {});
/// F as 32-bit indices (throws std::invalid_argument for negative indices).
std::vector<std::uint32_t> mesh_indices(const geometry::Mesh& mesh);

/// Uploads a mesh (throws engine::Error for an empty mesh).
engine::GpuMesh upload_mesh(engine::Context& context, const geometry::Mesh& mesh,
                            const std::string& attribute_field = {});

struct FrameOptions {
    std::uint32_t width = 1280;
    std::uint32_t height = 720;
    engine::OrbitCameraSpec camera;
    /// Shading parameters; the field-of-view tangents and attribute range are filled in.
    passes::ShadeParams shade;
};

/// The options `ramus demo` renders the built-in tree with (Z up, default orbit angles, framed);
/// the golden-image test uses the same.
FrameOptions demo_frame_options(std::uint32_t width, std::uint32_t height);

struct RenderedFrame {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<std::uint8_t> rgba;               ///< width*height*4 bytes, sRGB, rows top first
    std::vector<engine::ScopeTiming> gpu_timings; ///< per executed pass
    double wall_ms = 0.0; ///< graph build + compile + record + submit + wait (no PNG encoding)
};

/// The per-vertex scalar of the `scalar` style (--scalar NAME|FILE): a vertex field of the mesh,
/// or a text file of one value per vertex; empty: the first vertex field other than "u", else
/// "u", else zeros. Throws std::invalid_argument for an unknown field, an unreadable file or a
/// wrong count.
std::vector<float> resolve_vertex_scalar(const geometry::Mesh& mesh, const std::string& spec);

class FrameRenderer {
public:
    /// The context must outlive the renderer.
    explicit FrameRenderer(engine::Context& context);
    ~FrameRenderer();
    FrameRenderer(const FrameRenderer&) = delete;
    FrameRenderer& operator=(const FrameRenderer&) = delete;

    /// Renders one frame of the mesh (sizes as validated by parse_image_size).
    RenderedFrame render(const engine::GpuMesh& mesh, const FrameOptions& options);
    /// The illustrative frame (DESIGN.md steps 1-6): mask/depth -> contour geometry -> depth-aware
    /// JFA -> V -> composite attributes -> composite with the given styles; auto style keys
    /// (u-max, v-max, contour-near/far, scalar-min/max, contour-extrusion) are filled from the
    /// mesh, the scalar and the camera. scalar: one value per mesh vertex. dump: if not empty,
    /// writes DESIGN.md's intermediate buffers there (mask.png, depth.pfm, seed.pfm, v.pfm, u.pfm).
    RenderedFrame render_styled(const engine::GpuMesh& mesh, std::span<const float> scalar,
                                const FrameOptions& options, const StyleOptions& style,
                                const std::filesystem::path& dump = {});
    /// Graphviz dot of the last rendered frame's graph.
    std::string graphviz() const;

private:
    engine::Context& context_;
    engine::VulkanGraphBackend backend_;
    passes::MaskDepthKernels mask_depth_;
    passes::ShadeKernels shade_;
    passes::ContourKernels contour_;
    passes::JfaKernels jfa_;
    passes::VResolveKernels v_resolve_;
    passes::CompositeKernels composite_;
    std::filesystem::path texture_path_;
    bool texture_loaded_ = false;
    engine::GraphTimestamps timestamps_;
    engine::Buffer readback_;
    std::unique_ptr<engine::RenderGraph> graph_; // after backend_: destroyed first
};

/// Prints to stderr the median and minimum wall time and per-pass GPU time over the frames
/// (`--repeat N`; the first frame includes pipeline compilation on lavapipe).
void print_repeat_timings(const std::vector<RenderedFrame>& frames);

/// Writes a rendered frame as PNG (creating the parent directory), throws engine::Error.
void write_frame_png(const std::filesystem::path& path, const RenderedFrame& frame);

} // namespace ramus::app
