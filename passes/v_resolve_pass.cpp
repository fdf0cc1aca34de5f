#include "passes/v_resolve_pass.h"

#include "engine/core/error.h"
#include "engine/vulkan/context.h"

#include <cmath>
#include <string>

namespace ramus::passes {
namespace {

using engine::Access;
using engine::ImageHandle;

struct Push {
    std::int32_t size[2];
    float pixel_scale[2];
    float depth_ref;
    float two_a;
};

} // namespace

PixelScale perspective_pixel_scale(float fovy_radians, std::uint32_t height) {
    if (!(fovy_radians > 0.0f && fovy_radians < 3.1415f) || height == 0) {
        throw engine::Error("perspective_pixel_scale: fovy must be in (0, pi) and height > 0");
    }
    return {2.0f * std::tan(0.5f * fovy_radians) / float(height), 0.0f};
}

PixelScale orthographic_pixel_scale(float view_height, std::uint32_t height) {
    if (!(view_height > 0.0f) || !std::isfinite(view_height) || height == 0) {
        throw engine::Error("orthographic_pixel_scale: view height and image height must be > 0");
    }
    return {0.0f, view_height / float(height)};
}

VResolveKernels::VResolveKernels(engine::Context& context) : context_(&context) {
    layout_ = engine::DescriptorLayoutBuilder()
                  .binding(0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT)
                  .binding(1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT)
                  .binding(2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT)
                  .build(context);
    pipeline_ = engine::ComputePipelineBuilder()
                    .shader("v_resolve.comp")
                    .set_layout(layout_.get())
                    .push_constants(sizeof(Push))
                    .build(context);
    for (auto& pool : pools_) {
        pool = engine::DescriptorPool(context, 4, {{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 12}});
    }
}

VkDescriptorSet VResolveKernels::next_set(VkImageView seeds, VkImageView keys, VkImageView v) {
    frame_ = (frame_ + 1) % kFramesInFlight;
    pools_[frame_].reset();
    VkDescriptorSet set = pools_[frame_].allocate(layout_.get());
    engine::DescriptorWriter()
        .storage_image(0, seeds)
        .storage_image(1, keys)
        .storage_image(2, v)
        .update(*context_, set);
    return set;
}

VResolveOutputs add_v_resolve_pass(engine::RenderGraph& graph, VResolveKernels& kernels,
                                   const VResolveParams& params, const VResolveInputs& inputs) {
    const VkExtent2D extent = params.extent;
    if (extent.width == 0 || extent.height == 0) {
        throw engine::Error("v_resolve: frame extent must be non-zero");
    }
    const PixelScale ps = params.pixel_scale;
    if (!std::isfinite(ps.scale) || !std::isfinite(ps.offset) || ps.scale < 0.0f ||
        ps.offset < 0.0f || (ps.scale == 0.0f && ps.offset == 0.0f)) {
        throw engine::Error("v_resolve: pixel scale must be finite, non-negative and non-zero");
    }
    if (!(params.key_depth_ref > 0.0f) || !(params.key_exponent >= 0.0f)) {
        throw engine::Error("v_resolve: key encoding must have depth_ref > 0 and exponent >= 0");
    }
    ImageHandle v =
        graph.create_image("v", engine::ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
    struct Data {
        ImageHandle seeds, keys, v;
    };
    const Data& data = graph.add_pass<Data>(
        "v.resolve", engine::PassKind::Compute,
        [&](engine::PassBuilder& b, Data& d) {
            d.seeds = b.read(inputs.seeds, Access::StorageRead);
            d.keys = b.read(inputs.keys, Access::StorageRead);
            d.v = b.write(v, Access::StorageWrite);
        },
        [&kernels, extent, ps, ref = params.key_depth_ref,
         two_a = 2.0f * params.key_exponent](engine::PassContext& ctx, const Data& d) {
            VkCommandBuffer cmd = ctx.command_buffer();
            const VkDescriptorSet set = kernels.next_set(
                ctx.image_view(d.seeds), ctx.image_view(d.keys), ctx.image_view(d.v));
            const auto& p = kernels.pipeline();
            p.bind(cmd);
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout(), 0, 1, &set, 0,
                                    nullptr);
            const Push push{{std::int32_t(extent.width), std::int32_t(extent.height)},
                            {ps.scale, ps.offset},
                            ref,
                            two_a};
            vkCmdPushConstants(cmd, p.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push),
                               &push);
            vkCmdDispatch(cmd, (extent.width + 63) / 64, extent.height, 1);
        });
    return {data.v};
}

} // namespace ramus::passes
