#include "passes/frame/illustrative_frame.h"

#include "engine/core/error.h"
#include "passes/frame/screen_region.h"
#include "passes/frame/v_history.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ramus::frame {

FrameKernels::FrameKernels(engine::Context& context)
    : mask_depth(context), shade(context), contour(context), jfa(context), v_resolve(context),
      v_coherent(context), composite(context) {}

ResolvedStyle resolve_style(const StyleSettings& settings, const FrameScene& scene,
                            const FrameView& view) {
    if (scene.mesh == nullptr) {
        throw engine::Error("frame: no mesh");
    }
    if (view.extent.width == 0 || view.extent.height == 0) {
        throw engine::Error("frame size must be non-zero");
    }
    const engine::CameraMatrices& camera = view.camera;
    const float pixel_world =
        2.0f * camera.tan_half_fov_y * camera.center_depth / float(view.extent.height);
    const float radius = scene.mesh->bounds().radius();
    ResolvedStyle r;
    r.params = settings.params;
    resolve_lengths(settings, scene.vessel_radius, r.params);
    r.params.glow_radius = settings.glow_radius.value_or(
        default_glow_radius_px(scene.vessel_radius, pixel_world, view.extent.height));
    r.params.hatching.frequency = settings.hatching_frequency.value_or(
        default_hatching_frequency(scene.vessel_radius, pixel_world));
    // Floors relative to the scene, not absolute: meshes come in metres to micrometres.
    r.params.u_max = settings.u_max.value_or(
        std::max(scene.mesh->attribute_max(), std::numeric_limits<float>::min()));
    r.params.contour.near_depth = settings.contour_near.value_or(
        std::max(camera.center_depth - 0.6f * radius, 1e-3f * camera.center_depth));
    r.params.contour.far_depth = settings.contour_far.value_or(camera.center_depth + 0.6f * radius);
    r.params.scalar_min = settings.scalar_min.value_or(scene.scalar_min);
    r.params.scalar_max = settings.scalar_max.value_or(scene.scalar_max);
    // Auto: 1.2 px at every depth, not only at the camera distance (farther parts would get
    // sub-pixel quads that cover no pixel centre and lose their contour).
    const bool auto_extrusion = !settings.contour_extrusion || *settings.contour_extrusion <= 0.0f;
    r.contour_extrusion = auto_extrusion ? 1.2f * pixel_world : *settings.contour_extrusion;
    r.min_extrusion_px = auto_extrusion ? 1.2f : 0.0f;
    return r;
}

FrameGeometry add_frame_geometry(engine::RenderGraph& graph, FrameKernels& kernels,
                                 const FrameScene& scene, const FrameView& view,
                                 const ResolvedStyle& style) {
    if (scene.mesh == nullptr) {
        throw engine::Error("frame: no mesh");
    }
    if (view.extent.width == 0 || view.extent.height == 0) {
        throw engine::Error("frame size must be non-zero");
    }
    const engine::GpuMesh& mesh = *scene.mesh;
    const engine::CameraMatrices& camera = view.camera;
    const passes::PixelScale scale = passes::perspective_pixel_scale(
        2.0f * std::atan(camera.tan_half_fov_y), view.extent.height);
    FrameGeometry out;
    out.mesh = passes::import_mesh(graph, mesh);
    if (scene.scalar != VK_NULL_HANDLE) {
        engine::ImportedBuffer sb{};
        sb.buffer = scene.scalar;
        sb.size = scene.scalar_bytes;
        out.mesh.scalar = graph.import_buffer("scalar.vertices", sb);
        // Branch ids are categories: each triangle keeps one (no blend between ids).
        out.mesh.flat_scalar = (style.params.styles & passes::kStyleBranches) != 0;
    }
    out.mask_depth = passes::add_mask_depth_pass(graph, kernels.mask_depth, {camera}, out.mesh);
    passes::ContourParams cp;
    cp.extent = view.extent;
    cp.view = camera.view;
    cp.projection = camera.projection;
    cp.eye = camera.eye;
    cp.extrusion = style.contour_extrusion;
    cp.min_extrusion_px = style.min_extrusion_px;
    cp.pixel_scale = scale.scale;
    cp.pixel_offset = scale.offset;
    cp.triangle_count = mesh.index_count() / 3;
    cp.vertex_count = mesh.vertex_count();
    out.contour = passes::add_contour_pass(
        graph, kernels.contour, cp,
        {out.mesh.vertices, out.mesh.indices, out.mask_depth.depth, out.mask_depth.depth_buffer});
    return out;
}

FrameOutputs add_illustrative_frame(engine::RenderGraph& graph, FrameKernels& kernels,
                                    const FrameScene& scene, const FrameView& view,
                                    const ResolvedStyle& style) {
    if (scene.mesh == nullptr || scene.scalar == VK_NULL_HANDLE) {
        throw engine::Error("frame: a mesh and its scalar buffer are required");
    }
    const engine::CameraMatrices& camera = view.camera;
    const VkExtent2D extent = view.extent;
    const passes::PixelScale scale =
        passes::perspective_pixel_scale(2.0f * std::atan(camera.tan_half_fov_y), extent.height);
    FrameOutputs out;
    // The scalar target costs the raster a fourth colour attachment (on lavapipe 3-4x the
    // mask/depth time at 1920x1080): rasterize it only for the styles that read it.
    const passes::CompositeParams& sp = style.params;
    const bool hatching_scalar =
        (sp.styles & passes::kStyleHatching) != 0 && sp.hatching.scalar_drives_variation;
    const bool dash_scalar = (sp.styles & passes::kStyleContour) != 0 && sp.contour.dashed &&
                             sp.contour.dash_follows_scalar;
    const bool needs_scalar = (sp.styles & (passes::kStyleScalar | passes::kStyleBranches)) != 0 ||
                              hatching_scalar || dash_scalar;
    FrameScene raster_scene = scene;
    if (!needs_scalar) {
        raster_scene.scalar = VK_NULL_HANDLE;
    }
    const FrameGeometry geometry = add_frame_geometry(graph, kernels, raster_scene, view, style);
    out.mask_depth = geometry.mask_depth;
    out.contour = geometry.contour;
    const passes::MaskDepthOutputs& md = out.mask_depth;
    const passes::ContourOutputs& co = out.contour;

    passes::JfaParams jp;
    jp.extent = extent;
    jp.depth_ref = camera.center_depth;
    // Without the glow only surface and contour pixels read the seeds, and every seed lies in
    // the mesh's projection: the JFA covers that rectangle only (exact for those pixels).
    if ((style.params.styles & passes::kStyleGlow) == 0) {
        jp.region = screen_region(scene.mesh->positions(), camera, extent, style.min_extrusion_px);
        // Surface pixels find their seeds within a few vessel radii on screen (the real meshes
        // at the default camera: at most 9.7 r̄ at the reference depth, most below 4 r̄). The
        // device checks the guess and runs the full steps in frames where it falls short.
        const double rbar_px = scene.vessel_radius /
                               (double(scale.scale) * camera.center_depth + double(scale.offset));
        jp.max_distance_px = std::uint32_t(std::clamp(std::ceil(8.0 * rbar_px), 16.0, 16384.0));
        jp.verify_cap = true;
    }
    out.jfa =
        passes::add_jfa_pass(graph, kernels.jfa, jp, {co.contour_mask, co.contour_depth, md.depth});
    const passes::JfaOutputs& jo = out.jfa;
    out.v = passes::add_v_resolve_pass(graph, kernels.v_resolve,
                                       {extent, scale, jo.key_depth_ref, jo.key_exponent},
                                       {jo.seeds, jo.keys});

    passes::CompositeParams params = style.params;
    if (view.coherent != nullptr) {
        // Computes this frame's V itself (the V resolve pass stays culled).
        passes::VCoherentParams cp = view.coherent->params;
        cp.pixel_scale = scale.scale;
        cp.pixel_offset = scale.offset;
        cp.key_depth_ref = jo.key_depth_ref;
        cp.key_exponent = jo.key_exponent;
        out.v.v = passes::add_v_coherent_pass(graph, kernels.v_coherent, cp,
                                              {jo.seeds, jo.keys, md.depth, view.coherent->read},
                                              view.coherent->write)
                      .v;
        params.v_from_image = true;
    }
    params.tan_half_fov_x = camera.tan_half_fov_x;
    params.tan_half_fov_y = camera.tan_half_fov_y;
    params.pixel_scale = scale.scale;
    params.pixel_offset = scale.offset;
    params.key_depth_ref = jo.key_depth_ref;
    params.key_exponent = jo.key_exponent;
    params.region = jp.region; // holds every surface and contour pixel (whole frame with glow)
    out.colour = passes::add_composite_pass(
        graph, kernels.composite, params,
        {md.normal, md.depth, md.attribute, co.contour_depth, jo.seeds, jo.keys,
         // Unread without a scalar style: any R32F image.
         needs_scalar ? md.scalar : md.attribute, co.contour_uv, out.v.v});
    return out;
}

engine::ImageHandle add_shaded_frame(engine::RenderGraph& graph, FrameKernels& kernels,
                                     const engine::GpuMesh& mesh, const FrameView& view,
                                     passes::ShadeParams shade) {
    const passes::MaskDepthInputs inputs = passes::import_mesh(graph, mesh);
    const passes::MaskDepthOutputs targets =
        passes::add_mask_depth_pass(graph, kernels.mask_depth, {view.camera}, inputs);
    shade.tan_half_fov_x = view.camera.tan_half_fov_x;
    shade.tan_half_fov_y = view.camera.tan_half_fov_y;
    shade.attribute_min = mesh.attribute_min();
    shade.attribute_max = mesh.attribute_max();
    return passes::add_shade_pass(graph, kernels.shade, shade,
                                  {targets.normal, targets.depth, targets.attribute});
}

} // namespace ramus::frame
