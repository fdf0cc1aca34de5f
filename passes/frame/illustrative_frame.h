#pragma once
// The illustrative frame on a render graph (../shared/DESIGN.md "The frame", steps 1-6):
// mask/depth raster (with the scalar) -> contour geometry -> depth-aware JFA -> V resolve ->
// compositing. `ramus render`, `view`, `bench`, the Python module and the tests all build their
// frame with add_illustrative_frame; resolve_style is the one place automatic style values are
// filled in.
#include "engine/graph/render_graph.h"
#include "engine/scene/gpu_mesh.h"
#include "engine/scene/orbit_camera.h"
#include "passes/composite_pass.h"
#include "passes/contour_pass.h"
#include "passes/frame/style_settings.h"
#include "passes/jfa_pass.h"
#include "passes/mask_depth_pass.h"
#include "passes/shade_pass.h"
#include "passes/v_coherent_pass.h"
#include "passes/v_resolve_pass.h"

namespace ramus::engine {
class Context;
}

namespace ramus::frame {

/// The pipelines of every pass of the frame, created once per Context; they must outlive the
/// graphs that use them.
struct FrameKernels {
    explicit FrameKernels(engine::Context& context);
    passes::MaskDepthKernels mask_depth;
    passes::ShadeKernels shade;
    passes::ContourKernels contour;
    passes::JfaKernels jfa;
    passes::VResolveKernels v_resolve;
    passes::VCoherentKernels v_coherent;
    passes::CompositeKernels composite;
};

/// What the frame draws. The buffers must outlive the graph's executions.
struct FrameScene {
    const engine::GpuMesh* mesh = nullptr; ///< attribute = U
    /// One float per mesh vertex (mask_depth_pass.h upload_vertex_scalar).
    VkBuffer scalar = VK_NULL_HANDLE;
    VkDeviceSize scalar_bytes = 0;
    float scalar_min = 0.0f, scalar_max = 1.0f; ///< its range (the auto scalar-min/max)
    double vessel_radius = 1.0;                 ///< r̄ (mesh_scale.h), > 0
};

struct CoherentVFrame;

/// The camera and target size of one frame.
struct FrameView {
    VkExtent2D extent{0, 0};
    engine::CameraMatrices camera; ///< center_depth is the JFA's and the glow's reference depth
    /// The coherent V (v-mode coherent): the history this frame reads and writes (v_history.h);
    /// null: V per frame, the paper's.
    const CoherentVFrame* coherent = nullptr;
};

/// Every value the frame's passes need, automatic ones filled in.
struct ResolvedStyle {
    passes::CompositeParams params; ///< camera fields are set by add_illustrative_frame
    float contour_extrusion = 0.0f; ///< world units (> 0)
    float min_extrusion_px = 0.0f;  ///< 1.2 with an automatic extrusion, else 0
};

/// Fills the automatic values of `settings` from the scene and the view: world lengths from r̄,
/// the glow radius (3.8 r̄ at the reference depth), the hatching frequency (a stroke period of
/// r̄ / 4 within 8..16 px at the reference depth), u-max, the contour depth range (the mesh's
/// bounding sphere about the centre depth), the scalar range and the contour extrusion (1.2 px at
/// every depth). Throws std::invalid_argument for a non-positive r̄.
ResolvedStyle resolve_style(const StyleSettings& settings, const FrameScene& scene,
                            const FrameView& view);

/// The frame's images (valid handles after add_illustrative_frame; the graph owns them).
struct FrameOutputs {
    engine::ImageHandle colour; ///< RGBA8_UNORM, display-encoded (passes/composite_pass.h)
    passes::MaskDepthOutputs mask_depth;
    passes::ContourOutputs contour;
    passes::JfaOutputs jfa;
    /// The V image the frame is drawn with: per frame, the composite computes V from the seeds
    /// itself, so the graph culls this pass unless a later pass reads it (a dump, a reader of V);
    /// with FrameView::coherent, the coherent V (v_coherent_pass.h), which the composite reads.
    passes::VResolveOutputs v;
};

/// Frame steps 1-2: mask/depth raster (with the scalar when scene.scalar is set) and the contour
/// geometry drawn into the mask.
struct FrameGeometry {
    passes::MaskDepthInputs mesh;
    passes::MaskDepthOutputs mask_depth;
    passes::ContourOutputs contour;
};
FrameGeometry add_frame_geometry(engine::RenderGraph& graph, FrameKernels& kernels,
                                 const FrameScene& scene, const FrameView& view,
                                 const ResolvedStyle& style);

/// Declares the whole illustrative frame on `graph` (compile it with view.extent). Throws
/// engine::Error for a missing mesh or scalar, a zero extent or invalid parameters.
FrameOutputs add_illustrative_frame(engine::RenderGraph& graph, FrameKernels& kernels,
                                    const FrameScene& scene, const FrameView& view,
                                    const ResolvedStyle& style);

/// The plain shaded frame (mask/depth raster -> headlight shading); returns the colour image.
/// shade's field-of-view tangents and attribute range are filled from the view and the mesh.
engine::ImageHandle add_shaded_frame(engine::RenderGraph& graph, FrameKernels& kernels,
                                     const engine::GpuMesh& mesh, const FrameView& view,
                                     passes::ShadeParams shade);

} // namespace ramus::frame
