#pragma once
// Contour geometry and the class mask (paper Section 5 "Contour generation", Fig. 13, Fig. 18;
// DESIGN.md frame step 2): a compute pass finds the zero crossings of s = <n, v_cam> on triangle
// edges and writes extruded quads to a vertex buffer plus the indirect draw arguments; a graphics
// pass then draws the quads where they are visible (depth-tested against the raster's depth
// buffer and writing it, so the nearest of overlapping quads wins in any draw order) into the
// contour mask, their own depth (the silhouette's, which the JFA's filter compares) and the
// margin's own (U, V), which the composite reads for dashes and arrows. The JFA and the composite
// take the surface from the raster's depth; "contour.classes" combines both into the class mask
// and V's depth only for readers that want them in one image each (the graph culls it
// otherwise).
//
// Reads:  mesh vertices (storage: engine::MeshVertex, 7 floats), indices (storage, uint32),
//         depth (sampled, R32_SFLOAT linear view depth, 0 background; contour.classes only),
//         depth_buffer (depth attachment: tested, and written by the quads only)
// Writes: "contour.quads" (storage then vertex: 6 vertices of vec3 position + vec2 (U, V) per
//         quad), "contour.args" (VkDrawIndirectCommand + a counter), "contour_mask" (R8_UNORM
//         colour), "contour_depth" (R32_SFLOAT colour), "contour_uv" (R32G32_SFLOAT colour:
//         (U, max(V, 0)) of the visible quads, (0, -1) elsewhere), "contour.facing" (storage:
//         s = <n, v_cam> per vertex, float); "mask" (R8_UNORM) and "v_depth" (R32_SFLOAT) when read
// Queues: transfer (argument reset), compute (contour_facing.comp, contour_classify.comp: the
//         triangles with a crossing, contour_extract.comp: their quads, dispatched indirectly
//         over that list, "contour.list"), graphics (contour.{vert,frag};
//         fullscreen_triangle.vert + contour_classes.frag).
#include "engine/graph/render_graph.h"
#include "engine/vulkan/descriptors.h"
#include "engine/vulkan/handle.h"
#include "engine/vulkan/pipeline.h"

#include <array>
#include <cstdint>

#include <glm/glm.hpp>

namespace ramus::engine {
class Context;
}

namespace ramus::passes {

inline constexpr VkFormat kMaskFormat = VK_FORMAT_R8_UNORM;
inline constexpr VkFormat kVDepthFormat = VK_FORMAT_R32_SFLOAT;
inline constexpr VkFormat kContourUvFormat = VK_FORMAT_R32G32_SFLOAT;

struct ContourParams {
    VkExtent2D extent{0, 0};
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::vec3 eye{0.0f};
    bool orthographic = false;
    /// Orthographic: unit direction from the scene towards the camera (world).
    glm::vec3 view_dir{0.0f, 0.0f, 1.0f};
    /// Extrusion distance d along the normal (world units): the contour margin's width.
    float extrusion = 0.01f;
    /// Screen-space floor of the extrusion: at each crossing d >= min_extrusion_px * d_p(z), with
    /// d_p(z) = pixel_scale * z + pixel_offset the world size of one pixel at linear view depth z
    /// (v_resolve_pass.h PixelScale). A quad thinner than a pixel covers no pixel centre, so a
    /// structure farther than the depth the world d was chosen for would lose its contour pixels
    /// (and its margin) along parts of its silhouette. 0: off (d everywhere).
    float min_extrusion_px = 0.0f;
    float pixel_scale = 0.0f, pixel_offset = 0.0f;
    std::uint32_t triangle_count = 0;
    std::uint32_t vertex_count = 0;
    /// Quads the vertex buffer holds; crossings beyond are dropped. 0: one per triangle up to
    /// 65536.
    std::uint32_t max_quads = 0;
};

struct ContourInputs {
    engine::BufferHandle vertices;
    engine::BufferHandle indices;
    engine::ImageHandle depth;
    engine::ImageHandle depth_buffer;
};

struct ContourOutputs {
    /// 1 where the contour quads are visible, 0 elsewhere (the JFA's seeds).
    engine::ImageHandle contour_mask;
    /// The quads' linear depth where they are visible (the silhouette's), 0 elsewhere.
    engine::ImageHandle contour_depth;
    /// Combined by "contour.classes", which runs only when something reads them (dumps,
    /// benchmarks, tests): 0 background, 0.5 surface, 1 contour (mask.png / 255); and the
    /// linear depth with contour pixels at the contour's depth.
    engine::ImageHandle mask;
    engine::ImageHandle v_depth;
    /// (U, V >= 0) of the margin geometry on contour-quad pixels, (0, -1) elsewhere.
    engine::ImageHandle contour_uv;
    engine::BufferHandle facing; ///< s = <n, v_cam> per vertex (float)
    engine::BufferHandle quads;
    engine::BufferHandle args;
};

/// Pipelines, created once per Context (see JfaKernels for the descriptor frame ring).
class ContourKernels {
public:
    static constexpr std::uint32_t kFramesInFlight = 3;
    /// depth_buffer_format must be the raster pass's depth format.
    ContourKernels(engine::Context& context, VkFormat depth_buffer_format = VK_FORMAT_D32_SFLOAT);
    ContourKernels(const ContourKernels&) = delete;
    ContourKernels& operator=(const ContourKernels&) = delete;

    void begin_frame();
    VkDescriptorSet facing_set(VkBuffer vertices, VkBuffer facing);
    VkDescriptorSet classify_set(VkBuffer indices, VkBuffer facing, VkBuffer list);
    VkDescriptorSet extract_set(VkBuffer vertices, VkBuffer indices, VkBuffer quads, VkBuffer args,
                                VkBuffer facing, VkBuffer list);
    VkDescriptorSet classes_set(VkImageView depth, VkImageView contour_mask,
                                VkImageView contour_depth);
    const engine::Pipeline& facing() const { return facing_; }
    const engine::Pipeline& classify() const { return classify_; }
    const engine::Pipeline& extract() const { return extract_; }
    const engine::Pipeline& classes() const { return classes_; }
    const engine::Pipeline& quads() const { return quads_; }

private:
    engine::Context* context_;
    engine::UniqueSampler sampler_;
    engine::UniqueDescriptorSetLayout facing_layout_, classify_layout_, extract_layout_,
        classes_layout_;
    engine::Pipeline facing_, classify_, extract_, classes_, quads_;
    std::array<engine::DescriptorPool, kFramesInFlight> pools_;
    std::uint32_t frame_ = 0;
};

/// Throws engine::Error for a zero extent, triangle_count 0 or a non-positive extrusion.
ContourOutputs add_contour_pass(engine::RenderGraph& graph, ContourKernels& kernels,
                                const ContourParams& params, const ContourInputs& inputs);

} // namespace ramus::passes
