#include "passes/v_coherent_pass.h"

#include "engine/core/error.h"
#include "engine/scene/orbit_camera.h"
#include "engine/vulkan/context.h"

#include <cmath>

namespace ramus::passes {
namespace {

using engine::Access;
using engine::ImageHandle;

struct Push {
    float to_previous_clip[16];
    float ray[4];     // ray x, ray y, blend, tolerance
    float v_scale[4]; // pixel scale, offset; key depth_ref, 2a
    std::int32_t size[2];
    std::uint32_t history_valid;
};
static_assert(sizeof(Push) <= 128, "push constants beyond the guaranteed 128 bytes");

} // namespace

VCoherentParams coherent_params(const engine::CameraMatrices& camera,
                                const engine::CameraMatrices& previous, VkExtent2D extent) {
    VCoherentParams p;
    p.extent = extent;
    p.to_previous_clip = previous.projection * previous.view * glm::inverse(camera.view);
    // The view-space ray through NDC (1, 0) and (0, 1), scaled to depth 1.
    const glm::mat4 inv = glm::inverse(camera.projection);
    const glm::vec4 rx = inv * glm::vec4(1.0f, 0.0f, 0.5f, 1.0f);
    const glm::vec4 ry = inv * glm::vec4(0.0f, 1.0f, 0.5f, 1.0f);
    p.ray = {rx.x / -rx.z, ry.y / -ry.z};
    p.history_valid = true;
    return p;
}

VCoherentKernels::VCoherentKernels(engine::Context& context) : context_(&context) {
    engine::DescriptorLayoutBuilder lb;
    for (std::uint32_t i = 0; i < 6; ++i) {
        lb.binding(i, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT);
    }
    layout_ = lb.build(context);
    pipeline_ = engine::ComputePipelineBuilder()
                    .shader("v_coherent.comp")
                    .set_layout(layout_.get())
                    .push_constants(sizeof(Push))
                    .build(context);
    for (auto& pool : pools_) {
        pool = engine::DescriptorPool(context, 4, {{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 20}});
    }
}

VkDescriptorSet VCoherentKernels::next_set(const std::array<VkImageView, 6>& views) {
    frame_ = (frame_ + 1) % kFramesInFlight;
    pools_[frame_].reset();
    VkDescriptorSet set = pools_[frame_].allocate(layout_.get());
    engine::DescriptorWriter w;
    for (std::uint32_t i = 0; i < 6; ++i) {
        w.storage_image(i, views[i]);
    }
    w.update(*context_, set);
    return set;
}

VCoherentOutputs add_v_coherent_pass(engine::RenderGraph& graph, VCoherentKernels& kernels,
                                     const VCoherentParams& params, const VCoherentInputs& inputs,
                                     ImageHandle history_out) {
    const VkExtent2D extent = params.extent;
    if (extent.width == 0 || extent.height == 0) {
        throw engine::Error("v_coherent: frame extent must be non-zero");
    }
    if (!(params.blend > 0.0f && params.blend <= 1.0f)) {
        throw engine::Error("v_coherent: blend must be in (0, 1]");
    }
    if (!(params.depth_tolerance >= 0.0f) || !std::isfinite(params.depth_tolerance)) {
        throw engine::Error("v_coherent: depth tolerance must be finite and >= 0");
    }
    const float scale = params.pixel_scale, offset = params.pixel_offset;
    if (!std::isfinite(scale) || !std::isfinite(offset) || scale < 0.0f || offset < 0.0f ||
        (scale == 0.0f && offset == 0.0f) || !(params.key_depth_ref > 0.0f) ||
        !(params.key_exponent >= 0.0f)) {
        throw engine::Error("v_coherent: invalid pixel scale or key encoding");
    }
    Push push{};
    push.v_scale[0] = scale;
    push.v_scale[1] = offset;
    push.v_scale[2] = params.key_depth_ref;
    push.v_scale[3] = 2.0f * params.key_exponent;
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            push.to_previous_clip[4 * c + r] = params.to_previous_clip[c][r]; // column-major
        }
    }
    push.ray[0] = params.ray.x;
    push.ray[1] = params.ray.y;
    push.ray[2] = params.blend;
    push.ray[3] = params.depth_tolerance;
    push.size[0] = std::int32_t(extent.width);
    push.size[1] = std::int32_t(extent.height);
    push.history_valid = params.history_valid ? 1u : 0u;
    ImageHandle v =
        graph.create_image("v.coherent", engine::ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
    struct Data {
        ImageHandle seeds, keys, depth, history, v, history_out;
    };
    const Data& data = graph.add_pass<Data>(
        "v.coherent", engine::PassKind::Compute,
        [&](engine::PassBuilder& b, Data& d) {
            d.seeds = b.read(inputs.seeds, Access::StorageRead);
            d.keys = b.read(inputs.keys, Access::StorageRead);
            d.depth = b.read(inputs.depth, Access::StorageRead);
            d.history = b.read(inputs.history, Access::StorageRead);
            d.v = b.write(v, Access::StorageWrite);
            d.history_out = b.write(history_out, Access::StorageWrite);
        },
        [&kernels, push, extent](engine::PassContext& ctx, const Data& d) {
            VkCommandBuffer cmd = ctx.command_buffer();
            const VkDescriptorSet set = kernels.next_set(
                {ctx.image_view(d.seeds), ctx.image_view(d.depth), ctx.image_view(d.history),
                 ctx.image_view(d.v), ctx.image_view(d.history_out), ctx.image_view(d.keys)});
            const auto& p = kernels.pipeline();
            p.bind(cmd);
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout(), 0, 1, &set, 0,
                                    nullptr);
            vkCmdPushConstants(cmd, p.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push),
                               &push);
            vkCmdDispatch(cmd, (extent.width + 63) / 64, extent.height, 1);
        });
    return {data.v, data.history_out};
}

} // namespace ramus::passes
