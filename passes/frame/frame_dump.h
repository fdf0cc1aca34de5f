#pragma once
// `render --dump DIR` (../shared/DESIGN.md): the frame's intermediate buffers read back beside
// the colour image — mask.png (0 background, 128 surface, 255 contour), depth.pfm,
// contour_depth.pfm (the contour geometry's depth the JFA's depth filter compares), seed.pfm (pixel
// distance to the chosen seed), v.pfm, u.pfm.
#include "engine/graph/render_graph.h"
#include "engine/vulkan/buffer.h"
#include "passes/frame/illustrative_frame.h"

#include <filesystem>
#include <vector>

namespace ramus::frame {

/// Host-visible copies of the dumped images, filled by the frame's "dump" pass.
struct FrameDump {
    VkExtent2D extent{0, 0};
    std::vector<engine::Buffer> buffers; ///< mask, depth, contour depth, seeds, V, U
};

/// Declares the "dump" pass copying the frame's buffers into new host-visible buffers.
FrameDump add_frame_dump(engine::Context& context, engine::RenderGraph& graph,
                         const FrameOutputs& frame, VkExtent2D extent);

/// Writes the files of a finished frame's dump into dir (created). Throws engine::Error.
void write_frame_dump(const FrameDump& dump, const std::filesystem::path& dir);

} // namespace ramus::frame
