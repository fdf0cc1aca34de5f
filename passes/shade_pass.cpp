#include "passes/shade_pass.h"

#include "engine/core/error.h"
#include "engine/vulkan/context.h"

namespace ramus::passes {
namespace {
struct ShadePush {
    glm::vec4 base_colour;
    glm::vec4 background;
    glm::vec2 tan_half_fov;
    glm::vec2 attribute_range;
    std::uint32_t colour_by_attribute;
    float unused;
    float ambient;
    float specular;
};
static_assert(sizeof(ShadePush) == 64);
} // namespace

ShadeKernels::ShadeKernels(engine::Context& context)
    : context_(&context),
      layout_(engine::DescriptorLayoutBuilder()
                  .binding(0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT)
                  .binding(1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT)
                  .binding(2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT)
                  .binding(3, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT)
                  .build(context)),
      pipeline_(engine::ComputePipelineBuilder()
                    .shader("shade.comp")
                    .set_layout(layout_.get())
                    .push_constants(sizeof(ShadePush))
                    .build(context)),
      pool_(context, kMaxSets, {{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 4 * kMaxSets}}) {}

VkDescriptorSet ShadeKernels::descriptor_set(const std::array<VkImageView, 4>& views) {
    if (auto it = sets_.find(views); it != sets_.end()) {
        return it->second;
    }
    if (sets_.size() >= kMaxSets) {
        context_->wait_idle(); // no set may be in use when the pool is recycled
        pool_.reset();
        sets_.clear();
    }
    const VkDescriptorSet set = pool_.allocate(layout_.get());
    engine::DescriptorWriter()
        .storage_image(0, views[0])
        .storage_image(1, views[1])
        .storage_image(2, views[2])
        .storage_image(3, views[3])
        .update(*context_, set);
    sets_.emplace(views, set);
    return set;
}

engine::ImageHandle add_shade_pass(engine::RenderGraph& graph, ShadeKernels& kernels,
                                   const ShadeParams& params, const ShadeInputs& inputs) {
    if (!(params.tan_half_fov_x > 0.0f) || !(params.tan_half_fov_y > 0.0f)) {
        throw engine::Error("shade pass needs positive field-of-view tangents");
    }
    using engine::Access;
    engine::ImageHandle shaded =
        graph.create_image("shaded", engine::ImageDesc::frame_relative(kShadedFormat));
    ShadePush push{};
    push.base_colour = glm::vec4(params.base_colour, 1.0f);
    push.background = params.background;
    push.tan_half_fov = {params.tan_half_fov_x, params.tan_half_fov_y};
    push.attribute_range = {params.attribute_min, params.attribute_max};
    push.colour_by_attribute = params.colour_by_attribute ? 1u : 0u;
    push.ambient = params.ambient;
    push.specular = params.specular;
    ShadeKernels* k = &kernels;
    graph.add_pass(
        "shade", engine::PassKind::Compute,
        [&](engine::PassBuilder& b) {
            b.read(inputs.normal, Access::StorageRead);
            b.read(inputs.depth, Access::StorageRead);
            b.read(inputs.attribute, Access::StorageRead);
            shaded = b.write(shaded, Access::StorageWrite);
        },
        [inputs, shaded, push, k](engine::PassContext& ctx) {
            const VkCommandBuffer cmd = ctx.command_buffer();
            const VkDescriptorSet set =
                k->descriptor_set({ctx.image_view(inputs.normal), ctx.image_view(inputs.depth),
                                   ctx.image_view(inputs.attribute), ctx.image_view(shaded)});
            k->pipeline().bind(cmd);
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, k->pipeline().layout(), 0,
                                    1, &set, 0, nullptr);
            vkCmdPushConstants(cmd, k->pipeline().layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0,
                               sizeof(push), &push);
            const VkExtent2D extent = ctx.image_extent(shaded);
            vkCmdDispatch(cmd, (extent.width + 63) / 64, extent.height, 1);
        });
    return shaded;
}

} // namespace ramus::passes
