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
#include "geometry/shapes/tube_tree.h"
#include "passes/composite_pass.h"
#include "passes/contour_pass.h"
#include "passes/jfa_pass.h"
#include "passes/mask_depth_pass.h"
#include "passes/shade_pass.h"
#include "passes/v_resolve_pass.h"
#include "tools/app/style_options.h"

#include <chrono>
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
/// (empty: "u" when present, else 0). Normals are area-weighted and point outwards: they are
/// flipped when the capped volume is negative (inward-wound meshes, e.g. several VMTK/Gmsh
/// surfaces), so the contour geometry is extruded away from the surface (paper Fig. 13).
/// Throws std::invalid_argument for an unknown field.
std::vector<engine::MeshVertex> mesh_vertices(const geometry::Mesh& mesh,
                                              const std::string& attribute_field = {});
/// F as 32-bit indices (throws std::invalid_argument for negative indices).
std::vector<std::uint32_t> mesh_indices(const geometry::Mesh& mesh);

/// The size measures the world-unit style defaults scale with (style_options.h,
/// apply_length_defaults). The characteristic vessel radius r̄ = 2 |volume| / area is exact for
/// the lateral surface of a cylinder (2 pi r^2 L / 2 pi r L = r) and the area-weighted mean radius
/// of a tree of tubes. Open boundary loops are closed by flat fans about each loop's vertex
/// centroid before the volume is taken (divergence theorem about the vertex centroid); without
/// them an open straight tube would measure 2/3 of its volume (the missing caps become cones).
struct MeshScale {
    double area = 0.0;        ///< surface area (world units^2)
    double volume = 0.0;      ///< signed volume of the capped surface (< 0: normals inward)
    double open_volume = 0.0; ///< signed volume without the caps, about the vertex centroid
    int boundary_loops = 0;
    /// r̄ = 2 |volume| / area; for a degenerate surface (no area or volume) a tenth of the
    /// bounding-sphere radius.
    double radius = 0.0;
    bool inward() const { return volume < 0.0; }
};

/// Measures a triangle mesh (positions #V×3, faces #F×3, indices valid). Degenerate faces count
/// zero; non-manifold boundaries are capped loop by loop as geometry::Topology finds them.
MeshScale measure_mesh(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);

/// Uploads a mesh (throws engine::Error for an empty mesh).
engine::GpuMesh upload_mesh(engine::Context& context, const geometry::Mesh& mesh,
                            const std::string& attribute_field = {});

struct FrameOptions {
    std::uint32_t width = 1280;
    std::uint32_t height = 720;
    engine::OrbitCameraSpec camera;
    /// Shading parameters; the field-of-view tangents and attribute range are filled in.
    passes::ShadeParams shade;
    /// r̄ (MeshScale::radius) the world-unit style defaults derive from; 0: render_styled
    /// measures it from the GPU mesh (read back once per mesh).
    double vessel_radius = 0.0;
};

/// The options `ramus demo` renders the built-in tree with (Z up, default orbit angles, framed);
/// the golden-image test uses the same.
FrameOptions demo_frame_options(std::uint32_t width, std::uint32_t height);

/// The built-in tree as the `ramus demo` gallery renders it: U from the detected root (paper
/// Section 3; the generator's root end where detection finds none), the scalar = the local tube
/// radius, and its MeshScale. The golden-image test uses the same.
struct DemoScene {
    geometry::Mesh mesh; ///< with vertex field "u"
    std::vector<float> scalar;
    MeshScale scale;
    int root = -1;
};
DemoScene make_demo_scene(const geometry::TubeTree& tree);

struct RenderedFrame {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<std::uint8_t> rgba;               ///< width*height*4 bytes, sRGB, rows top first
    std::vector<engine::ScopeTiming> gpu_timings; ///< per executed pass
    double wall_ms = 0.0; ///< graph build + compile + record + submit + wait (no PNG encoding)
};

/// The per-vertex scalar of the `scalar` style (--scalar NAME|FILE): a vertex field of the mesh,
/// or a text file of one value per vertex; empty: the first vertex field other than "u" and
/// "feature" (in name order, e.g. "geodesic" of a `ramus param` PLY), else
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
    /// (u-max, contour-near/far, scalar-min/max, contour-extrusion: 1.2 px at every depth) are
    /// filled from the mesh, the scalar and the camera, and every unset world length and the glow
    /// radius from r̄ (options.vessel_radius, else measure(mesh); apply_length_defaults). scalar:
    /// one value per mesh vertex. dump: if not empty, writes DESIGN.md's intermediate buffers there
    /// (mask.png, depth.pfm, seed.pfm, v.pfm, u.pfm).
    RenderedFrame render_styled(const engine::GpuMesh& mesh, std::span<const float> scalar,
                                const FrameOptions& options, const StyleOptions& style,
                                const std::filesystem::path& dump = {});
    /// Graphviz dot of the last rendered frame's graph.
    std::string graphviz() const;
    /// MeshScale of a GPU mesh, read back from its buffers (cached for the last mesh).
    MeshScale measure(const engine::GpuMesh& mesh);

private:
    /// Compiles and runs the recorded graph (it ends in the readback pass), waits, and copies
    /// the frame out of the readback buffer; wall time counted from `start`.
    RenderedFrame execute_frame(const FrameOptions& options,
                                std::chrono::steady_clock::time_point start);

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
    struct MeasuredMesh {
        VkBuffer vertices = VK_NULL_HANDLE, indices = VK_NULL_HANDLE;
        std::uint32_t vertex_count = 0, index_count = 0;
        glm::vec3 min{0.0f}, max{0.0f};
        MeshScale scale;
    } measured_;
    engine::Buffer readback_;
    std::unique_ptr<engine::RenderGraph> graph_; // after backend_: destroyed first
};

/// Prints to stderr the median and minimum wall time and per-pass GPU time over the frames
/// (`--repeat N`; the first frame includes pipeline compilation on lavapipe).
void print_repeat_timings(const std::vector<RenderedFrame>& frames);

/// Writes a rendered frame as PNG (creating the parent directory), throws engine::Error.
void write_frame_png(const std::filesystem::path& path, const RenderedFrame& frame);

} // namespace ramus::app
