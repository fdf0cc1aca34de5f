#include "passes/mask_depth_pass.h"

#include "engine/core/error.h"
#include "engine/scene/gpu_mesh.h"
#include "engine/vulkan/context.h"
#include "engine/vulkan/transfer.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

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

// The vertex binding 0 layout and targets shared by both variants; the scalar one adds binding 1.
engine::GraphicsPipelineBuilder raster_builder() {
    engine::GraphicsPipelineBuilder b;
    b.vertex_binding(0, sizeof(engine::MeshVertex))
        .vertex_attribute(0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(engine::MeshVertex, position))
        .vertex_attribute(1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(engine::MeshVertex, normal))
        .vertex_attribute(2, 0, VK_FORMAT_R32_SFLOAT, offsetof(engine::MeshVertex, attribute))
        .depth(kDepthBufferFormat, true, true, VK_COMPARE_OP_LESS)
        .push_constants(VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
                        sizeof(RasterPush));
    return b;
}
} // namespace

glm::vec3 decode_view_normal(std::int16_t x, std::int16_t y) {
    // SNORM16: -32768 and -32767 both map to -1.
    const glm::vec2 e(std::max(float(x) / 32767.0f, -1.0f), std::max(float(y) / 32767.0f, -1.0f));
    glm::vec3 n(e, 1.0f - std::abs(e.x) - std::abs(e.y));
    const float t = std::max(-n.z, 0.0f);
    n.x += n.x >= 0.0f ? -t : t;
    n.y += n.y >= 0.0f ? -t : t;
    return glm::normalize(n);
}

MaskDepthKernels::MaskDepthKernels(engine::Context& context)
    : pipeline_(raster_builder()
                    .shaders("mesh.vert", "mesh.frag")
                    .color_formats({kNormalFormat, kLinearDepthFormat, kAttributeFormat})
                    .build(context)),
      scalar_pipeline_(
          raster_builder()
              .shaders("mesh_scalar.vert", "mesh_scalar.frag")
              .vertex_binding(1, sizeof(float))
              .vertex_attribute(3, 1, VK_FORMAT_R32_SFLOAT, 0)
              .color_formats({kNormalFormat, kLinearDepthFormat, kAttributeFormat, kScalarFormat})
              .build(context)),
      flat_scalar_pipeline_(
          raster_builder()
              .shaders("mesh_scalar_flat.vert", "mesh_scalar_flat.frag")
              .vertex_binding(1, sizeof(float))
              .vertex_attribute(3, 1, VK_FORMAT_R32_SFLOAT, 0)
              .color_formats({kNormalFormat, kLinearDepthFormat, kAttributeFormat, kScalarFormat})
              .build(context)) {}

engine::Buffer upload_vertex_scalar(engine::Context& context, std::span<const float> values) {
    if (values.empty()) {
        throw engine::Error("mask/depth: the scalar needs one value per vertex");
    }
    return engine::create_device_buffer(context, std::as_bytes(values),
                                        VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
}

engine::BufferHandle import_vertex_scalar(engine::RenderGraph& graph, const engine::Buffer& scalar,
                                          const std::string& name) {
    engine::ImportedBuffer imported;
    imported.buffer = scalar.handle();
    imported.size = scalar.size();
    return graph.import_buffer(name, imported);
}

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
    const bool with_scalar = inputs.scalar.valid();
    MaskDepthOutputs out;
    out.normal = graph.create_image("normal", ImageDesc::frame_relative(kNormalFormat));
    out.depth = graph.create_image("depth", ImageDesc::frame_relative(kLinearDepthFormat));
    out.attribute = graph.create_image("attribute", ImageDesc::frame_relative(kAttributeFormat));
    if (with_scalar) {
        out.scalar = graph.create_image("scalar", ImageDesc::frame_relative(kScalarFormat));
    }
    out.depth_buffer =
        graph.create_image("depth_buffer", ImageDesc::frame_relative(kDepthBufferFormat));

    const RasterPush push{params.camera.view, params.camera.projection};
    const engine::GpuMesh* mesh = inputs.mesh;
    const engine::Pipeline* pipeline = !with_scalar         ? &kernels.pipeline()
                                       : inputs.flat_scalar ? &kernels.flat_scalar_pipeline()
                                                            : &kernels.scalar_pipeline();
    graph.add_pass(
        "mask_depth", engine::PassKind::Graphics,
        [&](engine::PassBuilder& b) {
            b.read(inputs.vertices, Access::Vertex);
            b.read(inputs.indices, Access::Index);
            if (with_scalar) {
                b.read(inputs.scalar, Access::Vertex);
            }
            out.normal = b.write(out.normal, Access::ColorAttachment);
            out.depth = b.write(out.depth, Access::ColorAttachment);
            out.attribute = b.write(out.attribute, Access::ColorAttachment);
            if (with_scalar) {
                out.scalar = b.write(out.scalar, Access::ColorAttachment);
            }
            out.depth_buffer = b.write(out.depth_buffer, Access::DepthAttachment);
        },
        [out, inputs, push, mesh, pipeline, with_scalar](engine::PassContext& ctx) {
            const VkCommandBuffer cmd = ctx.command_buffer();
            if (with_scalar && ctx.buffer_size(inputs.scalar) <
                                   VkDeviceSize{mesh->vertex_count()} * sizeof(float)) {
                // The vertex stage would read past the buffer's end.
                throw engine::Error("mask/depth: the scalar buffer holds fewer values than the "
                                    "mesh has vertices");
            }
            const VkExtent2D extent = ctx.image_extent(out.normal);
            VkRenderingAttachmentInfo colours[4] = {
                colour_attachment(ctx.image_view(out.normal), ctx.image_layout(out.normal)),
                colour_attachment(ctx.image_view(out.depth), ctx.image_layout(out.depth)),
                colour_attachment(ctx.image_view(out.attribute), ctx.image_layout(out.attribute)),
                {},
            };
            if (with_scalar) {
                colours[3] =
                    colour_attachment(ctx.image_view(out.scalar), ctx.image_layout(out.scalar));
            }
            VkRenderingAttachmentInfo depth{};
            depth.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO;
            depth.imageView = ctx.image_view(out.depth_buffer);
            depth.imageLayout = ctx.image_layout(out.depth_buffer);
            depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
            depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
            depth.clearValue.depthStencil = {1.0f, 0};
            engine::cmd_begin_rendering(cmd, extent, std::span(colours, with_scalar ? 4 : 3),
                                        &depth);
            pipeline->bind(cmd);
            vkCmdPushConstants(cmd, pipeline->layout(),
                               VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                               sizeof(push), &push);
            const VkBuffer vertex_buffers[2] = {ctx.buffer(inputs.vertices),
                                                with_scalar ? ctx.buffer(inputs.scalar)
                                                            : VK_NULL_HANDLE};
            const VkDeviceSize offsets[2] = {0, 0};
            vkCmdBindVertexBuffers(cmd, 0, with_scalar ? 2 : 1, vertex_buffers, offsets);
            vkCmdBindIndexBuffer(cmd, ctx.buffer(inputs.indices), 0, VK_INDEX_TYPE_UINT32);
            vkCmdDrawIndexed(cmd, mesh->index_count(), 1, 0, 0, 0);
            vkCmdEndRendering(cmd);
        });
    return out;
}

} // namespace ramus::passes
