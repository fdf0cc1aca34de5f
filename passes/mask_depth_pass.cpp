#include "passes/mask_depth_pass.h"

#include "engine/core/error.h"
#include "engine/scene/gpu_mesh.h"
#include "engine/vulkan/context.h"

#include <cstddef>

namespace ramus::passes {
namespace {
struct RasterPush {
    glm::mat4 view;
    glm::mat4 projection;
};
static_assert(sizeof(RasterPush) == 128);

VkRenderingAttachmentInfo colour_attachment(VkImageView view, VkImageLayout layout) {
    VkRenderingAttachmentInfo a{};
    a.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO;
    a.imageView = view;
    a.imageLayout = layout;
    a.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    a.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    a.clearValue.color = {{0.0f, 0.0f, 0.0f, 0.0f}};
    return a;
}
} // namespace

MaskDepthKernels::MaskDepthKernels(engine::Context& context)
    : pipeline_(
          engine::GraphicsPipelineBuilder()
              .shaders("mesh.vert", "mesh.frag")
              .vertex_binding(0, sizeof(engine::MeshVertex))
              .vertex_attribute(0, 0, VK_FORMAT_R32G32B32_SFLOAT,
                                offsetof(engine::MeshVertex, position))
              .vertex_attribute(1, 0, VK_FORMAT_R32G32B32_SFLOAT,
                                offsetof(engine::MeshVertex, normal))
              .vertex_attribute(2, 0, VK_FORMAT_R32_SFLOAT, offsetof(engine::MeshVertex, attribute))
              .color_formats({kNormalFormat, kLinearDepthFormat, kAttributeFormat})
              .depth(kDepthBufferFormat, true, true, VK_COMPARE_OP_LESS)
              .push_constants(VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
                              sizeof(RasterPush))
              .build(context)) {}

MaskDepthInputs import_mesh(engine::RenderGraph& graph, const engine::GpuMesh& mesh,
                            const std::string& name) {
    MaskDepthInputs inputs;
    inputs.mesh = &mesh;
    engine::ImportedBuffer vertices;
    vertices.buffer = mesh.vertex_buffer().handle();
    vertices.size = mesh.vertex_buffer().size();
    inputs.vertices = graph.import_buffer(name + ".vertices", vertices);
    engine::ImportedBuffer indices;
    indices.buffer = mesh.index_buffer().handle();
    indices.size = mesh.index_buffer().size();
    inputs.indices = graph.import_buffer(name + ".indices", indices);
    return inputs;
}

MaskDepthOutputs add_mask_depth_pass(engine::RenderGraph& graph, const MaskDepthKernels& kernels,
                                     const MaskDepthParams& params, const MaskDepthInputs& inputs) {
    if (!inputs.mesh) {
        throw engine::Error("mask/depth pass without a mesh");
    }
    using engine::Access;
    using engine::ImageDesc;
    MaskDepthOutputs out;
    out.normal = graph.create_image("normal", ImageDesc::frame_relative(kNormalFormat));
    out.depth = graph.create_image("depth", ImageDesc::frame_relative(kLinearDepthFormat));
    out.attribute = graph.create_image("attribute", ImageDesc::frame_relative(kAttributeFormat));
    out.depth_buffer =
        graph.create_image("depth_buffer", ImageDesc::frame_relative(kDepthBufferFormat));

    const RasterPush push{params.camera.view, params.camera.projection};
    const engine::GpuMesh* mesh = inputs.mesh;
    const engine::Pipeline* pipeline = &kernels.pipeline();
    graph.add_pass(
        "mask_depth", engine::PassKind::Graphics,
        [&](engine::PassBuilder& b) {
            b.read(inputs.vertices, Access::Vertex);
            b.read(inputs.indices, Access::Index);
            out.normal = b.write(out.normal, Access::ColorAttachment);
            out.depth = b.write(out.depth, Access::ColorAttachment);
            out.attribute = b.write(out.attribute, Access::ColorAttachment);
            out.depth_buffer = b.write(out.depth_buffer, Access::DepthAttachment);
        },
        [out, inputs, push, mesh, pipeline](engine::PassContext& ctx) {
            const VkCommandBuffer cmd = ctx.command_buffer();
            const VkExtent2D extent = ctx.image_extent(out.normal);
            const VkRenderingAttachmentInfo colours[3] = {
                colour_attachment(ctx.image_view(out.normal), ctx.image_layout(out.normal)),
                colour_attachment(ctx.image_view(out.depth), ctx.image_layout(out.depth)),
                colour_attachment(ctx.image_view(out.attribute), ctx.image_layout(out.attribute)),
            };
            VkRenderingAttachmentInfo depth{};
            depth.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO;
            depth.imageView = ctx.image_view(out.depth_buffer);
            depth.imageLayout = ctx.image_layout(out.depth_buffer);
            depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
            depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
            depth.clearValue.depthStencil = {1.0f, 0};
            VkRenderingInfo rendering{};
            rendering.sType = VK_STRUCTURE_TYPE_RENDERING_INFO;
            rendering.renderArea = {{0, 0}, extent};
            rendering.layerCount = 1;
            rendering.colorAttachmentCount = 3;
            rendering.pColorAttachments = colours;
            rendering.pDepthAttachment = &depth;
            vkCmdBeginRendering(cmd, &rendering);
            pipeline->bind(cmd);
            const VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height),
                                      0.0f, 1.0f};
            const VkRect2D scissor{{0, 0}, extent};
            vkCmdSetViewport(cmd, 0, 1, &viewport);
            vkCmdSetScissor(cmd, 0, 1, &scissor);
            vkCmdPushConstants(cmd, pipeline->layout(),
                               VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                               sizeof(push), &push);
            const VkBuffer vertex_buffer = ctx.buffer(inputs.vertices);
            const VkDeviceSize offset = 0;
            vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer, &offset);
            vkCmdBindIndexBuffer(cmd, ctx.buffer(inputs.indices), 0, VK_INDEX_TYPE_UINT32);
            vkCmdDrawIndexed(cmd, mesh->index_count(), 1, 0, 0, 0);
            vkCmdEndRendering(cmd);
        });
    return out;
}

} // namespace ramus::passes
