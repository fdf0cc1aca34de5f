#pragma once
// Depth-aware Jump Flooding (paper Section 3 "Screen-space: V", Fig. 6; Section 4.2; Rong & Tan
// 2006) as render-graph passes: DESIGN.md frame steps 3 (seed init) and 4 (JFA steps).
//
// Reads:  mask  (sampled; UNORM, 0 background / 0.5 surface / 1 contour, as mask.png)
//         depth (sampled; R32_SFLOAT linear view depth, > 0 on surface and contour pixels)
// Writes: seeds (graph ping-pong pair "jfa.seeds", R32_UINT: nearest eligible contour pixel
//               packed x | y << 16, 0xffffffff = none; storage image)
//         keys  ("jfa.keys", R32_SFLOAT: 0 background, +w(depth) surface, -w(depth) contour with
//               w(z) = (z / depth_ref)^(2a), see shaders/common/jfa_common.glsl)
// Queue:  compute (and transfer: the fallback's reset). Shaders: jfa_init.comp,
//         jfa_step_b{1,2}{1,2}.comp (64x1 workgroups), jfa_step_check_b*.comp, jfa_arm.comp.
//
// Register blocking: an invocation owns BX x BY pixels spaced k apart whose 3x3 taps overlap, so
// the seeds and seed weights of (BX+2)(BY+2) taps serve 9 BX BY candidates; on lavapipe the cost
// follows the 32-bit values loaded per pixel (LAVAPIPE.md). The result is identical to the
// one-pixel-per-invocation JFA.
//
// Ranking (exact within what the JFA propagates): a contour pixel is its own seed; a surface pixel
// takes the nearest seed (pixels, Euclidean) whose depth is larger than its own (no pixel refers to
// the contour of a nearer, overlapping segment; the paper assumes no self-intersection); a
// background pixel takes the seed minimising d_c * d^a.
//
// Steps: full mode runs ceil(log2(max(w, h))) steps n/2 ... 1 over every pixel. A cap
// (max_distance_px > 0) starts at the smallest power of two K with 2K - 1 >= cap, so seeds still
// reach every pixel within the cap; a region restricts the work to a rectangle that must hold every
// surface and contour pixel plus the largest background distance wanted (pixels outside keep "no
// seed"). extra_passes appends steps 2^(e-1) ... 1 (JFA+1, JFA+2). A verified cap (verify_cap)
// makes the last capped step flag a surface pixel whose seed lies near the capped reach, then adds
// "jfa.arm" and the full steps "jfa.full.*", dispatched indirectly from the buffer "jfa.fallback"
// with zero workgroups unless armed: a frame pays for the full JFA only when the cap was too short.
#include "engine/core/pixel_region.h"
#include "engine/graph/render_graph.h"
#include "engine/vulkan/descriptors.h"
#include "engine/vulkan/handle.h"
#include "engine/vulkan/pipeline.h"

#include <array>
#include <cstdint>
#include <vector>

namespace ramus::engine {
class Context;
}

namespace ramus::passes {

/// A rectangle of the frame in pixels; width == 0 means the whole frame.
using JfaRegion = engine::PixelRegion;

struct JfaParams {
    /// The frame size the graph is compiled with (the graph is re-declared for a new size).
    VkExtent2D extent{0, 0};
    /// a in d_c * d^a for background pixels (paper 4.2: 3). 0 gives the plain nearest seed.
    float exponent = 3.0f;
    /// Any depth of the scene's range (e.g. the camera's distance to the model): the background
    /// weight is evaluated as (d / depth_ref)^(2a), which keeps it in float range.
    float depth_ref = 1.0f;
    /// 0: all log2 steps (the paper's setting). Otherwise the largest distance in pixels the frame
    /// needs (widest half-width on screen, glow radius); steps above it are skipped.
    std::uint32_t max_distance_px = 0;
    /// With max_distance_px: the cap is a guess that the device checks. When a surface pixel's
    /// seed lies within two pixels of what the capped steps reach, the full steps (n/2 ... 1)
    /// run after them in the same frame (indirect dispatches, zero workgroups otherwise), so the
    /// result is the full JFA's wherever the cap was too short. false: the cap is trusted.
    bool verify_cap = false;
    JfaRegion region{};
    /// JFA+k: extra steps after the last step of size 1 (0, 1 or 2).
    std::uint32_t extra_passes = 0;
    /// Largest register blocking per axis (1 or 2 pixels per invocation); 1 gives the classic
    /// one-pixel-per-invocation JFA (for comparisons). Measured on lavapipe at 1080p: 2x2 is
    /// ~1.5x faster than 1x1; 4x1, 4x2 and 4x4 were slower than 2x2 (register pressure).
    std::uint32_t max_block = 2;
};

struct JfaInputs {
    engine::ImageHandle mask;
    engine::ImageHandle depth;
    /// Optional: the raster's linear depth (> 0 on the surface). Then mask and depth describe
    /// the contour pixels only (passes/contour_pass.h contour_mask, contour_depth) and every
    /// other pixel with surface_depth > 0 is a surface pixel at that depth.
    engine::ImageHandle surface_depth{};
};

struct JfaOutputs {
    engine::ImageHandle seeds; ///< the ping-pong image holding the final seeds
    engine::ImageHandle keys;
    std::uint32_t steps = 0;    ///< JFA step dispatches recorded (without init)
    float key_depth_ref = 1.0f; ///< the key encoding, for add_v_resolve_pass
    float key_exponent = 3.0f;
    /// Full steps recorded after a verified cap (run only when armed), 0 without.
    std::uint32_t fallback_steps = 0;
};

/// One planned step: size k and the pixels-per-invocation blocking (BX x BY, 1 or 2 each).
struct JfaStep {
    std::uint32_t step = 1;
    std::uint32_t block_x = 1, block_y = 1;
    std::uint32_t invocations_x = 0, invocations_y = 0;
};

/// The step sizes and blocking the pass records for params (extent, region, cap, extras).
std::vector<JfaStep> plan_jfa_steps(const JfaParams& params);

/// The full steps a verified cap may arm (plan_jfa_steps without the cap, padded to an even
/// count); empty without verify_cap or when the cap drops no step.
std::vector<JfaStep> plan_jfa_fallback_steps(const JfaParams& params);

/// The region the pass covers: params.region clipped to the frame, or the whole frame.
JfaRegion effective_region(const JfaParams& params);

/// Pipelines, sampler and descriptor pools of the JFA, created once per Context; must outlive the
/// graphs that use it. Descriptor sets are allocated per recorded frame from a ring of pools: at
/// most kFramesInFlight frames recorded with it may be pending on the GPU at once.
class JfaKernels {
public:
    static constexpr std::uint32_t kFramesInFlight = 3;
    explicit JfaKernels(engine::Context& context);
    JfaKernels(const JfaKernels&) = delete;
    JfaKernels& operator=(const JfaKernels&) = delete;

    // Used by the pass callbacks.
    void begin_frame();
    VkDescriptorSet init_set(VkImageView mask, VkImageView depth, VkImageView surface_depth,
                             VkImageView seeds, VkImageView keys);
    VkDescriptorSet step_set(VkImageView src, VkImageView dst, VkImageView keys);
    VkDescriptorSet check_step_set(VkImageView src, VkImageView dst, VkImageView keys,
                                   VkBuffer fallback);
    VkDescriptorSet arm_set(VkBuffer fallback);
    const engine::Pipeline& init_pipeline() const { return init_; }
    const engine::Pipeline& arm_pipeline() const { return arm_; }
    /// Created on first use (each costs an LLVM compile on lavapipe).
    /// check: the last step of a verified cap (jfa_step_check_b*.comp).
    const engine::Pipeline& step_pipeline(std::uint32_t bx, std::uint32_t by, bool check = false);

private:
    engine::Context* context_;
    engine::UniqueSampler sampler_;
    engine::UniqueDescriptorSetLayout init_layout_, step_layout_, check_step_layout_, arm_layout_;
    engine::Pipeline init_, arm_;
    std::array<engine::Pipeline, 8> steps_; // (bx, by) = 11, 21, 12, 22; then the checking ones
    std::array<engine::DescriptorPool, kFramesInFlight> pools_;
    std::uint32_t frame_ = 0;
};

/// Declares seed init and the JFA steps on the graph; compile the graph with params.extent (mask
/// and depth must have that size). Throws engine::Error for a zero extent, a region not inside the
/// frame, extra_passes > 2 or a negative / non-finite exponent or depth_ref <= 0.
JfaOutputs add_jfa_pass(engine::RenderGraph& graph, JfaKernels& kernels, const JfaParams& params,
                        const JfaInputs& inputs);

} // namespace ramus::passes
