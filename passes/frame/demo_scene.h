#pragma once
// The built-in demo vessel tree as `ramus demo` and the golden-image tests render it.
#include "geometry/mesh/mesh.h"
#include "geometry/mesh/mesh_scale.h"
#include "geometry/shapes/tube_tree.h"
#include "passes/frame/frame_renderer.h"

#include <cstdint>
#include <vector>

namespace ramus::frame {

/// The options `ramus demo` renders the built-in tree with (Z up, default orbit angles, framed).
FrameOptions demo_frame_options(std::uint32_t width, std::uint32_t height);

/// The tree parameterized as every tool does it (geometry::parameterize: detected root, the one
/// fallback rule), the scalar = the local tube radius, and its MeshScale.
struct DemoScene {
    geometry::Mesh mesh; ///< with vertex field "u"
    std::vector<float> scalar;
    geometry::MeshScale scale;
    int root = -1;
};
DemoScene make_demo_scene(const geometry::TubeTree& tree);

} // namespace ramus::frame
