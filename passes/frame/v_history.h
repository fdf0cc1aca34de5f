#pragma once
// The coherent V's history (passes/v_coherent_pass.h) as graph resources that live across frames:
// two RG32F images (V and depth) of the frame's size, owned here and imported into each frame's
// graph — the frame reads the one the previous frame wrote and writes the other. It also decides
// how a frame uses it (no ghosting, no smearing across a cut):
//   - no history: the first frame, a new size, after reset(), or a cut — the view direction
//     turned by more than kCutDegrees or the eye moved by more than kCutDistance × its distance
//     since the last frame, or the field of view changed;
//   - the camera did not move since the last frame: no history read, V is that view's per-frame
//     V (so the first frame after the camera stops already equals it);
//   - otherwise the style's v-blend.
#include "engine/graph/render_graph.h"
#include "engine/scene/orbit_camera.h"
#include "engine/vulkan/image.h"
#include "passes/v_coherent_pass.h"

#include <array>

namespace ramus::engine {
class Context;
}

namespace ramus::frame {

inline constexpr float kCutDegrees = 10.0f;
inline constexpr float kCutDistance = 0.2f;
/// The depth tolerance of the history's surface test, in mean vessel radii r̄.
inline constexpr double kHistoryDepthRadii = 0.25;

/// One frame's use of the history: the imports and the pass's parameters.
struct CoherentVFrame {
    engine::ImageHandle read, write;
    passes::VCoherentParams params;
};

/// Whether going from `previous` to `camera` is a cut (see above).
bool camera_cut(const engine::CameraMatrices& previous, const engine::CameraMatrices& camera);

class VHistory {
public:
    /// The context must outlive the history.
    explicit VHistory(engine::Context& context) : context_(&context) {}

    /// Imports the history images for a frame of `camera` at `extent` (created, or re-created for
    /// a new size after waiting for the device) and returns how the frame uses them. `blend` in
    /// (0, 1]; `depth_tolerance` in world units. Call in submission order, once per frame.
    CoherentVFrame begin_frame(engine::RenderGraph& graph, const engine::CameraMatrices& camera,
                               VkExtent2D extent, float blend, float depth_tolerance);
    /// The next frame starts without history (and takes neither image's content or layout as
    /// known: also right after a frame that failed before it was submitted).
    void reset() { written_ = {false, false}; }

private:
    engine::Context* context_;
    std::array<engine::Image, 2> images_;
    /// Each image holds a frame's history (its layout is GENERAL): the last frame's image is what
    /// the next frame may read; reset() and a new size clear both.
    std::array<bool, 2> written_{};
    int next_ = 0; ///< the image the next frame writes
    engine::CameraMatrices camera_;
};

} // namespace ramus::frame
