#pragma once
// `render --dump DIR` (../shared/DESIGN.md): the frame's intermediate buffers read back beside
// the colour image — mask.png (0 background, 128 surface, 255 contour), depth.pfm,
// contour_depth.pfm (the contour geometry's depth the JFA's depth filter compares), seed.pfm (pixel
// distance to the chosen seed), v.pfm, u.pfm, position.pfm (world position, 3 channels, NaN on
// the background) — plain PFM without comment lines — and dump.json saying what each holds, the
// camera, the mesh and the style.
#include "engine/graph/render_graph.h"
#include "engine/vulkan/buffer.h"
#include "passes/frame/illustrative_frame.h"

#include <filesystem>
#include <vector>

namespace ramus::frame {

/// FrameDump::buffers, in this order.
enum DumpBuffer : std::size_t {
    kDumpMask,
    kDumpDepth,
    kDumpContourDepth,
    kDumpSeeds,
    kDumpV,
    kDumpU
};

/// Host-visible copies of the dumped images, filled by the frame's "dump" pass, and what
/// dump.json says about the frame.
struct FrameDump {
    VkExtent2D extent{0, 0};
    std::vector<engine::Buffer> buffers; ///< mask, depth, contour depth, seeds, V, U
    engine::CameraMatrices camera;
    engine::Bounds mesh_bounds;
    std::uint32_t mesh_vertices = 0, mesh_triangles = 0;
    double vessel_radius = 0.0;
    passes::CompositeParams style; ///< the resolved style the frame was drawn with
};

/// Declares the "dump" pass copying the frame's buffers into new host-visible buffers.
FrameDump add_frame_dump(engine::Context& context, engine::RenderGraph& graph,
                         const FrameOutputs& frame, const FrameScene& scene, const FrameView& view,
                         const ResolvedStyle& style);

/// Writes the files of a finished frame's dump into dir (created). Throws engine::Error.
void write_frame_dump(const FrameDump& dump, const std::filesystem::path& dir);

} // namespace ramus::frame
