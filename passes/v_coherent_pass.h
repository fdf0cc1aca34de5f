#pragma once
// The coherent V (issue 18; the paper's stated limitation is V recomputed per frame, so it swims
// when the camera moves): V carried on the surface from the previous frame. Each surface pixel's
// point is projected into the previous frame; where that frame saw the same surface (four history
// texels whose depth matches the point's depth there within a tolerance, bilinear), V starts from
// the previous frame's V and moves towards this frame's V by `blend`; elsewhere (disocclusion,
// no history) it is this frame's V. The history is a pair of images that lives across frames
// (frame/v_history.h imports them): this pass reads the previous frame's and writes this one's.
//
// Reads:  seeds + keys (jfa_pass: this frame's V, computed as v_resolve_pass does), depth (R32F
//         linear view depth, 0 on the background, mask_depth_pass), history (RG32F: the
//         previous frame's V and depth)
// Writes: "v.coherent" (R32F, the V the composite reads), history_out (RG32F: V and depth)
// Queue:  compute. Shader: v_coherent.comp (64x1 workgroups). Perspective cameras only.
#include "engine/graph/render_graph.h"
#include "engine/vulkan/descriptors.h"
#include "engine/vulkan/handle.h"
#include "engine/vulkan/pipeline.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>

namespace ramus::engine {
class Context;
struct CameraMatrices;
} // namespace ramus::engine

namespace ramus::passes {

inline constexpr VkFormat kVHistoryFormat = VK_FORMAT_R32G32_SFLOAT;

struct VCoherentParams {
    VkExtent2D extent{0, 0};
    /// This frame's view space -> the previous frame's clip space (previous projection × previous
    /// view × inverse of this view).
    glm::mat4 to_previous_clip{1.0f};
    /// View-space ray of NDC (x, y): (x · ray_x, y · ray_y, −1) per unit of depth.
    glm::vec2 ray{1.0f, 1.0f};
    /// Share of this frame's V taken per frame where history exists, in (0, 1]; 1 = per-frame V.
    float blend = 1.0f;
    /// World units: a history texel is the same surface when its depth is this close.
    float depth_tolerance = 0.0f;
    /// False: no usable history (first frame, a cut), V = this frame's V.
    bool history_valid = false;
    /// This frame's V from the seeds, as v_resolve_pass's VResolveParams: d_p = pixel_scale · z +
    /// pixel_offset (passes never include each other: the two floats of its PixelScale).
    float pixel_scale = 0.0f, pixel_offset = 0.0f;
    float key_depth_ref = 1.0f;
    float key_exponent = 3.0f;
};

/// The parameters for a frame of `camera` after one of `previous` (perspective cameras).
VCoherentParams coherent_params(const engine::CameraMatrices& camera,
                                const engine::CameraMatrices& previous, VkExtent2D extent);

struct VCoherentInputs {
    engine::ImageHandle seeds, keys, depth, history;
};

struct VCoherentOutputs {
    engine::ImageHandle v;       ///< "v.coherent"
    engine::ImageHandle history; ///< history_out after the write
};

class VCoherentKernels {
public:
    static constexpr std::uint32_t kFramesInFlight = 3;
    explicit VCoherentKernels(engine::Context& context);
    VCoherentKernels(const VCoherentKernels&) = delete;
    VCoherentKernels& operator=(const VCoherentKernels&) = delete;

    VkDescriptorSet next_set(const std::array<VkImageView, 6>& views);
    const engine::Pipeline& pipeline() const { return pipeline_; }

private:
    engine::Context* context_;
    engine::UniqueDescriptorSetLayout layout_;
    engine::Pipeline pipeline_;
    std::array<engine::DescriptorPool, kFramesInFlight> pools_;
    std::uint32_t frame_ = 0;
};

/// Declares "v.coherent" writing `history_out` (an RG32F image of the frame's size, e.g. an
/// import). Throws engine::Error for a zero extent, a blend outside (0, 1], a negative tolerance
/// or an invalid pixel scale or key encoding.
VCoherentOutputs add_v_coherent_pass(engine::RenderGraph& graph, VCoherentKernels& kernels,
                                     const VCoherentParams& params, const VCoherentInputs& inputs,
                                     engine::ImageHandle history_out);

} // namespace ramus::passes
