#include "passes/jfa_pass.h"

#include "engine/core/error.h"
#include "engine/vulkan/context.h"
#include "engine/vulkan/sampler.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <string>

namespace ramus::passes {
namespace {

using engine::Access;
using engine::ImageDesc;
using engine::ImageHandle;
using engine::PassBuilder;
using engine::PassContext;
using engine::PassKind;

constexpr std::uint32_t kGroupX = 64; // LAVAPIPE.md: 64x1 workgroups were fastest
constexpr std::uint32_t kSetsPerFrame = 40;

struct StepPush {
    std::int32_t origin[2];
    std::int32_t size[2];
    std::int32_t frame_max[2];
    std::int32_t step;
    std::int32_t log2_step;
    float background_a;
    float limit2; // the checking step's (jfa_step_check_b*.comp)
};

// "jfa.fallback" (shaders/jfa_arm.comp): needed, step count, 2 pad words, then per full step
// (x, y, z, full x) as 4 words.
constexpr VkDeviceSize kFallbackHeaderBytes = 16;
constexpr VkDeviceSize kFallbackStepBytes = 16;

struct InitPush {
    std::int32_t origin[2];
    std::int32_t size[2];
    float inv_depth_ref;
    float two_a;
    std::uint32_t surface_from_depth;
};

/// Invocations covering n pixels along one axis with b pixels per invocation spaced k apart
/// (see block_base() in common/jfa_step.glsl).
std::uint32_t invocations(std::uint32_t n, std::uint32_t k, std::uint32_t b) {
    if (b == 1) {
        return n;
    }
    const std::uint32_t span = b * k;
    const std::uint32_t groups = (n + span - 1) / span;
    return (groups - 1) * k + std::min(k, n - (groups - 1) * span);
}

std::uint32_t div_up(std::uint32_t a, std::uint32_t b) {
    return (a + b - 1) / b;
}

std::uint32_t variant_index(std::uint32_t bx, std::uint32_t by) {
    return (bx == 2 ? 1u : 0u) + (by == 2 ? 2u : 0u);
}

engine::UniqueDescriptorSetLayout storage_layout(engine::Context& ctx, std::uint32_t first,
                                                 std::uint32_t count,
                                                 engine::DescriptorLayoutBuilder b = {}) {
    for (std::uint32_t i = first; i < first + count; ++i) {
        b.binding(i, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT);
    }
    return b.build(ctx);
}

void validate(const JfaParams& p) {
    if (p.extent.width == 0 || p.extent.height == 0 || p.extent.width > 16384 ||
        p.extent.height > 16384) {
        throw engine::Error("jfa: frame extent " + std::to_string(p.extent.width) + "x" +
                            std::to_string(p.extent.height) + " outside [1, 16384]");
    }
    if (p.max_block != 1 && p.max_block != 2) {
        throw engine::Error("jfa: max_block must be 1 or 2");
    }
    if (p.extra_passes > 2) {
        throw engine::Error("jfa: extra_passes must be 0, 1 or 2");
    }
    if (!std::isfinite(p.exponent) || p.exponent < 0.0f || p.exponent > 16.0f) {
        throw engine::Error("jfa: exponent must be finite and in [0, 16]");
    }
    if (!std::isfinite(p.depth_ref) || p.depth_ref <= 0.0f) {
        throw engine::Error("jfa: depth_ref must be positive and finite");
    }
    if (!p.region.whole_frame() && !p.region.inside(p.extent.width, p.extent.height)) {
        throw engine::Error("jfa: region " + p.region.to_string() + " is not inside the frame");
    }
}

} // namespace

JfaRegion effective_region(const JfaParams& params) {
    return params.region.in_frame(params.extent.width, params.extent.height);
}

std::vector<JfaStep> plan_jfa_steps(const JfaParams& params) {
    validate(params);
    const JfaRegion r = effective_region(params);
    const std::uint32_t n = std::max(r.width, r.height);
    // Largest step: n/2 rounded up to a power of two (ceil(log2 n) steps in all).
    std::uint32_t top = 1;
    while (top * 2 < n) {
        top *= 2;
    }
    if (n <= 1) {
        top = 0;
    }
    if (params.max_distance_px > 0) {
        std::uint32_t k = 1;
        while (2 * k - 1 < params.max_distance_px) {
            k *= 2;
        }
        top = std::min(top, k);
    }
    std::vector<std::uint32_t> sizes;
    for (std::uint32_t k = top; k >= 1; k /= 2) {
        sizes.push_back(k);
    }
    for (std::uint32_t e = params.extra_passes; e >= 1; --e) {
        sizes.push_back(1u << (e - 1));
    }
    std::vector<JfaStep> steps;
    for (const std::uint32_t k : sizes) {
        // Pick the blocking with the fewest taps loaded in all (taps per invocation times
        // invocations); 2x blocking along an axis wastes slots when 2k exceeds the extent.
        JfaStep best;
        double best_cost = 0.0;
        for (std::uint32_t by = 1; by <= params.max_block; by *= 2) {
            for (std::uint32_t bx = 1; bx <= params.max_block; bx *= 2) {
                const std::uint32_t ix = invocations(r.width, k, bx);
                const std::uint32_t iy = invocations(r.height, k, by);
                const double cost = double(ix) * iy * ((bx + 2) * (by + 2) * 2.0 + bx * by * 2.0);
                if (best.invocations_x == 0 || cost < best_cost) {
                    best = {k, bx, by, ix, iy};
                    best_cost = cost;
                }
            }
        }
        steps.push_back(best);
    }
    return steps;
}

std::vector<JfaStep> plan_jfa_fallback_steps(const JfaParams& params) {
    if (!params.verify_cap || params.max_distance_px == 0) {
        return {};
    }
    JfaParams full = params;
    full.max_distance_px = 0;
    std::vector<JfaStep> steps = plan_jfa_steps(full);
    if (steps.size() == plan_jfa_steps(params).size()) {
        return {}; // the cap drops no step
    }
    // An even count: a run that is not armed leaves the result where the capped steps put it,
    // which is then the same image of the ping-pong pair as after an armed run.
    if (steps.size() % 2 == 1) {
        steps.push_back(steps.back());
    }
    return steps;
}

JfaKernels::JfaKernels(engine::Context& context) : context_(&context) {
    sampler_ = engine::create_sampler(context, VK_FILTER_NEAREST);
    engine::DescriptorLayoutBuilder init_builder;
    init_builder.binding(0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT)
        .binding(1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT)
        .binding(4, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT);
    init_layout_ = storage_layout(context, 2, 2, init_builder);
    step_layout_ = storage_layout(context, 0, 3);
    engine::DescriptorLayoutBuilder check_builder;
    check_builder.binding(3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT);
    check_step_layout_ = storage_layout(context, 0, 3, check_builder);
    arm_layout_ = engine::DescriptorLayoutBuilder()
                      .binding(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT)
                      .build(context);
    arm_ = engine::ComputePipelineBuilder()
               .shader("jfa_arm.comp")
               .set_layout(arm_layout_.get())
               .build(context);
    init_ = engine::ComputePipelineBuilder()
                .shader("jfa_init.comp")
                .set_layout(init_layout_.get())
                .push_constants(sizeof(InitPush))
                .build(context);
    for (auto& pool : pools_) {
        pool = engine::DescriptorPool(context, kSetsPerFrame,
                                      {{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, kSetsPerFrame * 3},
                                       {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 3},
                                       {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2}});
    }
}

void JfaKernels::begin_frame() {
    frame_ = (frame_ + 1) % kFramesInFlight;
    pools_[frame_].reset();
}

VkDescriptorSet JfaKernels::init_set(VkImageView mask, VkImageView depth, VkImageView surface_depth,
                                     VkImageView seeds, VkImageView keys) {
    VkDescriptorSet set = pools_[frame_].allocate(init_layout_.get());
    engine::DescriptorWriter()
        .sampled_image(0, mask, sampler_.get())
        .sampled_image(1, depth, sampler_.get())
        .storage_image(2, seeds)
        .storage_image(3, keys)
        .sampled_image(4, surface_depth, sampler_.get())
        .update(*context_, set);
    return set;
}

VkDescriptorSet JfaKernels::step_set(VkImageView src, VkImageView dst, VkImageView keys) {
    VkDescriptorSet set = pools_[frame_].allocate(step_layout_.get());
    engine::DescriptorWriter()
        .storage_image(0, src)
        .storage_image(1, dst)
        .storage_image(2, keys)
        .update(*context_, set);
    return set;
}

VkDescriptorSet JfaKernels::check_step_set(VkImageView src, VkImageView dst, VkImageView keys,
                                           VkBuffer fallback) {
    VkDescriptorSet set = pools_[frame_].allocate(check_step_layout_.get());
    engine::DescriptorWriter()
        .storage_image(0, src)
        .storage_image(1, dst)
        .storage_image(2, keys)
        .storage_buffer(3, fallback)
        .update(*context_, set);
    return set;
}

VkDescriptorSet JfaKernels::arm_set(VkBuffer fallback) {
    VkDescriptorSet set = pools_[frame_].allocate(arm_layout_.get());
    engine::DescriptorWriter().storage_buffer(0, fallback).update(*context_, set);
    return set;
}

const engine::Pipeline& JfaKernels::step_pipeline(std::uint32_t bx, std::uint32_t by, bool check) {
    engine::Pipeline& p = steps_[variant_index(bx, by) + (check ? 4 : 0)];
    if (!p) {
        p = engine::ComputePipelineBuilder()
                .shader(std::string(check ? "jfa_step_check_b" : "jfa_step_b") +
                        std::to_string(bx) + std::to_string(by) + ".comp")
                .set_layout(check ? check_step_layout_.get() : step_layout_.get())
                .push_constants(sizeof(StepPush))
                .build(*context_);
    }
    return p;
}

namespace {

// "jfa.fallback" with every full step's indirect command at zero workgroups and its full count
// beside it (shaders/jfa_arm.comp), written before the checking step.
engine::BufferHandle add_fallback_reset(engine::RenderGraph& graph,
                                        const std::vector<JfaStep>& full) {
    engine::BufferHandle fallback = graph.create_buffer(
        "jfa.fallback", {kFallbackHeaderBytes + kFallbackStepBytes * full.size(), 0, 0});
    std::vector<std::uint32_t> words = {0, std::uint32_t(full.size()), 0, 0};
    for (const JfaStep& st : full) {
        words.insert(words.end(), {0, st.invocations_y, 1, div_up(st.invocations_x, kGroupX)});
    }
    struct ResetData {
        engine::BufferHandle fallback;
    };
    const ResetData& rd = graph.add_pass<ResetData>(
        "jfa.fallback.reset", PassKind::Transfer,
        [&](PassBuilder& b, ResetData& d) { d.fallback = b.write(fallback, Access::TransferDst); },
        [words](PassContext& ctx, const ResetData& d) {
            vkCmdUpdateBuffer(ctx.command_buffer(), ctx.buffer(d.fallback), 0,
                              words.size() * sizeof(std::uint32_t), words.data());
        });
    return rd.fallback;
}

// Gives the full steps their workgroups when the checking step set the flag.
engine::BufferHandle add_fallback_arm(engine::RenderGraph& graph, JfaKernels& kernels,
                                      engine::BufferHandle fallback) {
    struct ArmData {
        engine::BufferHandle fallback;
    };
    const ArmData& ad = graph.add_pass<ArmData>(
        "jfa.arm", PassKind::Compute,
        [&](PassBuilder& b, ArmData& d) {
            d.fallback = b.write(fallback, Access::StorageReadWrite);
        },
        [&kernels](PassContext& ctx, const ArmData& d) {
            const VkDescriptorSet set = kernels.arm_set(ctx.buffer(d.fallback));
            engine::cmd_dispatch_compute(ctx.command_buffer(), kernels.arm_pipeline(), set, nullptr,
                                         0, 1);
        });
    return ad.fallback;
}

} // namespace

JfaOutputs add_jfa_pass(engine::RenderGraph& graph, JfaKernels& kernels, const JfaParams& params,
                        const JfaInputs& inputs) {
    const std::vector<JfaStep> steps = plan_jfa_steps(params);
    const JfaRegion region = effective_region(params);
    const VkExtent2D extent = params.extent;

    engine::PingPong seeds =
        graph.create_ping_pong("jfa.seeds", ImageDesc::frame_relative(VK_FORMAT_R32_UINT));
    ImageHandle keys =
        graph.create_image("jfa.keys", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));

    // Both images of the pair start as "no seed" (a clear: cheap next to a pass): pixels outside
    // the region keep it in whichever image ends up holding the result, and inside the region
    // every step writes its target before the next reads it.
    struct ClearData {
        ImageHandle seed0, seed1;
    };
    const ClearData& clear = graph.add_pass<ClearData>(
        "jfa.clear", PassKind::Transfer,
        [&](PassBuilder& b, ClearData& d) {
            d.seed0 = b.write(seeds.images[0], Access::TransferDst);
            d.seed1 = b.write(seeds.images[1], Access::TransferDst);
        },
        [](PassContext& ctx, const ClearData& d) {
            VkClearColorValue none{};
            none.uint32[0] = 0xffffffffu;
            const VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
            for (const ImageHandle h : {d.seed0, d.seed1}) {
                vkCmdClearColorImage(ctx.command_buffer(), ctx.image(h), ctx.image_layout(h), &none,
                                     1, &all);
            }
        });
    seeds.images[0] = clear.seed0;
    seeds.images[1] = clear.seed1;

    // Seed init over the region: contour pixels become seeds, every pixel gets its key.
    struct InitData {
        ImageHandle mask, depth, surface_depth, seeds, keys;
    };
    const bool surface_from_depth = inputs.surface_depth.valid();
    const InitData& init = graph.add_pass<InitData>(
        "jfa.init", PassKind::Compute,
        [&](PassBuilder& b, InitData& d) {
            d.mask = b.read(inputs.mask, Access::Sampled);
            d.depth = b.read(inputs.depth, Access::Sampled);
            d.surface_depth =
                surface_from_depth ? b.read(inputs.surface_depth, Access::Sampled) : d.depth;
            d.seeds = b.write(seeds.target(), Access::StorageWrite);
            d.keys = b.write(keys, Access::StorageWrite);
        },
        [&kernels, region, inv_ref = 1.0f / params.depth_ref, two_a = 2.0f * params.exponent,
         surface_from_depth](PassContext& ctx, const InitData& d) {
            kernels.begin_frame();
            const VkDescriptorSet set = kernels.init_set(
                ctx.image_view(d.mask), ctx.image_view(d.depth), ctx.image_view(d.surface_depth),
                ctx.image_view(d.seeds), ctx.image_view(d.keys));
            const InitPush push{{region.x, region.y},
                                {std::int32_t(region.width), std::int32_t(region.height)},
                                inv_ref,
                                two_a,
                                surface_from_depth ? 1u : 0u};
            engine::cmd_dispatch_compute(ctx.command_buffer(), kernels.init_pipeline(), set, &push,
                                         sizeof(push), div_up(region.width, kGroupX),
                                         region.height);
        });
    seeds.advance(init.seeds);
    keys = init.keys;

    const float background_a = params.exponent > 0.0f ? 1.0f : 0.0f;
    const std::vector<JfaStep> full = plan_jfa_fallback_steps(params);
    engine::BufferHandle fallback;
    if (!full.empty()) {
        fallback = add_fallback_reset(graph, full);
    }
    // The steps K ... 1 reach seeds within 2K - 1 pixels; the checking step arms the full steps
    // for a seed within two pixels of that.
    const float reach = steps.empty() ? 0.0f : float(2 * steps.front().step - 1);
    const float limit = std::max(0.0f, reach - 2.0f);
    enum class Mode { Direct, Check, Indirect };
    // Declares one step; Check: the last capped step, which also sets the fallback's flag;
    // Indirect: a full step, dispatched from its command at `slot`.
    const auto add_step = [&](const std::string& name, const JfaStep st, Mode mode,
                              std::uint32_t slot) {
        struct StepData {
            ImageHandle src, dst, keys;
            engine::BufferHandle fallback;
        };
        const StepData& sd = graph.add_pass<StepData>(
            name, PassKind::Compute,
            [&](PassBuilder& b, StepData& d) {
                d.src = b.read(seeds.current(), Access::StorageRead);
                d.keys = b.read(keys, Access::StorageRead);
                d.dst = b.write(seeds.target(), Access::StorageWrite);
                if (mode == Mode::Check) {
                    d.fallback = b.write(fallback, Access::StorageReadWrite);
                } else if (mode == Mode::Indirect) {
                    d.fallback = b.read(fallback, Access::Indirect);
                }
            },
            [&kernels, st, region, extent, background_a, mode, slot,
             limit2 = limit * limit](PassContext& ctx, const StepData& d) {
                VkCommandBuffer cmd = ctx.command_buffer();
                const bool check = mode == Mode::Check;
                const VkDescriptorSet set =
                    check ? kernels.check_step_set(ctx.image_view(d.src), ctx.image_view(d.dst),
                                                   ctx.image_view(d.keys), ctx.buffer(d.fallback))
                          : kernels.step_set(ctx.image_view(d.src), ctx.image_view(d.dst),
                                             ctx.image_view(d.keys));
                const StepPush push{
                    {region.x, region.y},
                    {std::int32_t(region.width), std::int32_t(region.height)},
                    {std::int32_t(extent.width) - 1, std::int32_t(extent.height) - 1},
                    std::int32_t(st.step),
                    std::countr_zero(st.step),
                    background_a,
                    limit2};
                const auto& p = kernels.step_pipeline(st.block_x, st.block_y, check);
                if (mode == Mode::Indirect) {
                    engine::cmd_dispatch_compute_indirect(
                        cmd, p, set, &push, sizeof(push), ctx.buffer(d.fallback),
                        kFallbackHeaderBytes + kFallbackStepBytes * slot);
                } else {
                    engine::cmd_dispatch_compute(cmd, p, set, &push, sizeof(push),
                                                 div_up(st.invocations_x, kGroupX),
                                                 st.invocations_y);
                }
            });
        seeds.advance(sd.dst);
        if (mode == Mode::Check) {
            fallback = sd.fallback;
        }
    };
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const bool last = i + 1 == steps.size();
        add_step("jfa.step" + std::to_string(i) + ".k" + std::to_string(steps[i].step), steps[i],
                 last && !full.empty() ? Mode::Check : Mode::Direct, 0);
    }
    if (!full.empty()) {
        fallback = add_fallback_arm(graph, kernels, fallback);
        for (std::size_t i = 0; i < full.size(); ++i) {
            add_step("jfa.full.step" + std::to_string(i) + ".k" + std::to_string(full[i].step),
                     full[i], Mode::Indirect, std::uint32_t(i));
        }
    }
    return {seeds.current(),
            keys,
            static_cast<std::uint32_t>(steps.size()),
            params.depth_ref,
            params.exponent,
            std::uint32_t(full.size())};
}

} // namespace ramus::passes
