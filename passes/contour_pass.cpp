#include "passes/contour_pass.h"

#include "engine/core/error.h"
#include "engine/vulkan/context.h"
#include "engine/vulkan/sampler.h"

#include <algorithm>
#include <cmath>

namespace ramus::passes {
namespace {

using engine::Access;
using engine::BufferHandle;
using engine::ImageHandle;

struct FacingPush {
    float eye[4];
    float view_dir[4];
    std::uint32_t vertex_count;
};

struct ClassifyPush {
    std::uint32_t triangle_count;
    std::uint32_t capacity;
};

struct ExtractPush {
    std::uint32_t list_capacity;
    std::uint32_t capacity;
    float extrusion;
    float pad0;
    float depth_row[4]; // linear view depth = -(dot(row.xyz, p) + row.w)
    float min_extrusion_px;
    float pixel_scale;
    float pixel_offset;
};

struct DrawPush {
    glm::mat4 view;
    glm::mat4 projection;
};

constexpr VkDeviceSize kQuadVertexBytes = 5 * sizeof(float);
constexpr VkDeviceSize kArgsBytes = 5 * sizeof(std::uint32_t);
// contour.list: a VkDispatchIndirectCommand, the crossing count, then the triangle ids.
constexpr VkDeviceSize kListHeaderBytes = 4 * sizeof(std::uint32_t);

/// A colour target that starts as `clear` (nullptr: every pixel is written).
VkRenderingAttachmentInfo colour(VkImageView view, VkImageLayout layout,
                                 const VkClearColorValue* clear = nullptr) {
    VkRenderingAttachmentInfo a{};
    a.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO;
    a.imageView = view;
    a.imageLayout = layout;
    a.loadOp = clear != nullptr ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    if (clear != nullptr) {
        a.clearValue.color = *clear;
    }
    a.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    return a;
}

} // namespace

ContourKernels::ContourKernels(engine::Context& context, VkFormat depth_buffer_format)
    : context_(&context) {
    sampler_ = engine::create_sampler(context, VK_FILTER_NEAREST);
    engine::DescriptorLayoutBuilder eb;
    for (std::uint32_t i = 0; i < 6; ++i) {
        eb.binding(i, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT);
    }
    extract_layout_ = eb.build(context);
    engine::DescriptorLayoutBuilder cb;
    for (std::uint32_t i = 0; i < 3; ++i) {
        cb.binding(i, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT);
    }
    classify_layout_ = cb.build(context);
    classify_ = engine::ComputePipelineBuilder()
                    .shader("contour_classify.comp")
                    .set_layout(classify_layout_.get())
                    .push_constants(sizeof(ClassifyPush))
                    .build(context);
    facing_layout_ = engine::DescriptorLayoutBuilder()
                         .binding(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT)
                         .binding(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT)
                         .build(context);
    facing_ = engine::ComputePipelineBuilder()
                  .shader("contour_facing.comp")
                  .set_layout(facing_layout_.get())
                  .push_constants(sizeof(FacingPush))
                  .build(context);
    classes_layout_ =
        engine::DescriptorLayoutBuilder()
            .binding(0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT)
            .binding(1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT)
            .binding(2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT)
            .build(context);
    extract_ = engine::ComputePipelineBuilder()
                   .shader("contour_extract.comp")
                   .set_layout(extract_layout_.get())
                   .push_constants(sizeof(ExtractPush))
                   .build(context);
    classes_ = engine::GraphicsPipelineBuilder()
                   .shaders("fullscreen_triangle.vert", "contour_classes.frag")
                   .color_formats({kMaskFormat, kVDepthFormat})
                   .set_layout(classes_layout_.get())
                   .build(context);
    quads_ = engine::GraphicsPipelineBuilder()
                 .shaders("contour.vert", "contour.frag")
                 .vertex_binding(0, std::uint32_t(kQuadVertexBytes))
                 .vertex_attribute(0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0)
                 .vertex_attribute(1, 0, VK_FORMAT_R32G32_SFLOAT, 3 * sizeof(float))
                 .color_formats({kMaskFormat, kVDepthFormat, kContourUvFormat})
                 .depth(depth_buffer_format, true, true, VK_COMPARE_OP_LESS_OR_EQUAL)
                 .push_constants(VK_SHADER_STAGE_VERTEX_BIT, sizeof(DrawPush))
                 .build(context);
    for (auto& pool : pools_) {
        pool = engine::DescriptorPool(context, 5,
                                      {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 16},
                                       {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 6}});
    }
}

void ContourKernels::begin_frame() {
    frame_ = (frame_ + 1) % kFramesInFlight;
    pools_[frame_].reset();
}

VkDescriptorSet ContourKernels::facing_set(VkBuffer vertices, VkBuffer facing) {
    VkDescriptorSet set = pools_[frame_].allocate(facing_layout_.get());
    engine::DescriptorWriter()
        .storage_buffer(0, vertices)
        .storage_buffer(1, facing)
        .update(*context_, set);
    return set;
}

VkDescriptorSet ContourKernels::classify_set(VkBuffer indices, VkBuffer facing, VkBuffer list) {
    VkDescriptorSet set = pools_[frame_].allocate(classify_layout_.get());
    engine::DescriptorWriter()
        .storage_buffer(0, indices)
        .storage_buffer(1, facing)
        .storage_buffer(2, list)
        .update(*context_, set);
    return set;
}

VkDescriptorSet ContourKernels::extract_set(VkBuffer vertices, VkBuffer indices, VkBuffer quads,
                                            VkBuffer args, VkBuffer facing, VkBuffer list) {
    VkDescriptorSet set = pools_[frame_].allocate(extract_layout_.get());
    engine::DescriptorWriter()
        .storage_buffer(0, vertices)
        .storage_buffer(1, indices)
        .storage_buffer(2, quads)
        .storage_buffer(3, args)
        .storage_buffer(4, facing)
        .storage_buffer(5, list)
        .update(*context_, set);
    return set;
}

VkDescriptorSet ContourKernels::classes_set(VkImageView depth, VkImageView contour_mask,
                                            VkImageView contour_depth) {
    VkDescriptorSet set = pools_[frame_].allocate(classes_layout_.get());
    engine::DescriptorWriter()
        .sampled_image(0, depth, sampler_.get())
        .sampled_image(1, contour_mask, sampler_.get())
        .sampled_image(2, contour_depth, sampler_.get())
        .update(*context_, set);
    return set;
}

ContourOutputs add_contour_pass(engine::RenderGraph& graph, ContourKernels& kernels,
                                const ContourParams& params, const ContourInputs& inputs) {
    if (params.extent.width == 0 || params.extent.height == 0) {
        throw engine::Error("contour: frame extent must be non-zero");
    }
    if (params.triangle_count == 0 || params.vertex_count == 0) {
        throw engine::Error("contour: the mesh has no triangles");
    }
    if (!(params.extrusion > 0.0f) || !std::isfinite(params.extrusion)) {
        throw engine::Error("contour: extrusion must be positive and finite");
    }
    if (!(params.min_extrusion_px >= 0.0f) || !std::isfinite(params.min_extrusion_px) ||
        !(params.pixel_scale >= 0.0f) || !(params.pixel_offset >= 0.0f) ||
        !std::isfinite(params.pixel_scale) || !std::isfinite(params.pixel_offset)) {
        throw engine::Error(
            "contour: min_extrusion_px and the pixel scale must be finite and >= 0");
    }
    const std::uint32_t max_quads =
        params.max_quads ? params.max_quads : std::min<std::uint32_t>(params.triangle_count, 65536);
    const std::uint32_t capacity = 6 * max_quads;
    ContourOutputs out;
    out.facing =
        graph.create_buffer("contour.facing", {4 * VkDeviceSize(params.vertex_count), 0, 0});
    out.quads = graph.create_buffer("contour.quads", {capacity * kQuadVertexBytes, 0, 0});
    out.args = graph.create_buffer("contour.args", {kArgsBytes, 0, 0});
    BufferHandle list =
        graph.create_buffer("contour.list", {kListHeaderBytes + 4 * VkDeviceSize(max_quads), 0, 0});
    out.contour_mask =
        graph.create_image("contour_mask", engine::ImageDesc::frame_relative(kMaskFormat));
    out.contour_depth =
        graph.create_image("contour_depth", engine::ImageDesc::frame_relative(kVDepthFormat));
    out.mask = graph.create_image("mask", engine::ImageDesc::frame_relative(kMaskFormat));
    out.v_depth = graph.create_image("v_depth", engine::ImageDesc::frame_relative(kVDepthFormat));
    out.contour_uv =
        graph.create_image("contour_uv", engine::ImageDesc::frame_relative(kContourUvFormat));

    struct ResetData {
        BufferHandle args, list;
    };
    const ResetData& rd = graph.add_pass<ResetData>(
        "contour.reset", engine::PassKind::Transfer,
        [&](engine::PassBuilder& b, ResetData& d) {
            d.args = b.write(out.args, Access::TransferDst);
            d.list = b.write(list, Access::TransferDst);
        },
        [&kernels](engine::PassContext& ctx, const ResetData& d) {
            kernels.begin_frame();
            const std::uint32_t args[5] = {0, 1, 0, 0, 0};
            vkCmdUpdateBuffer(ctx.command_buffer(), ctx.buffer(d.args), 0, sizeof(args), args);
            const std::uint32_t header[4] = {0, 1, 1, 0};
            vkCmdUpdateBuffer(ctx.command_buffer(), ctx.buffer(d.list), 0, sizeof(header), header);
        });
    out.args = rd.args;
    list = rd.list;

    FacingPush fp{};
    fp.eye[0] = params.eye.x;
    fp.eye[1] = params.eye.y;
    fp.eye[2] = params.eye.z;
    fp.eye[3] = params.orthographic ? 0.0f : 1.0f;
    const glm::vec3 dir = glm::normalize(params.view_dir);
    fp.view_dir[0] = dir.x;
    fp.view_dir[1] = dir.y;
    fp.view_dir[2] = dir.z;
    fp.vertex_count = params.vertex_count;
    struct FacingData {
        BufferHandle vertices, facing;
    };
    const FacingData& fd = graph.add_pass<FacingData>(
        "contour.facing", engine::PassKind::Compute,
        [&](engine::PassBuilder& b, FacingData& d) {
            d.vertices = b.read(inputs.vertices, Access::StorageRead);
            d.facing = b.write(out.facing, Access::StorageWrite);
        },
        [fp, &kernels](engine::PassContext& ctx, const FacingData& d) {
            VkCommandBuffer cmd = ctx.command_buffer();
            const VkDescriptorSet set =
                kernels.facing_set(ctx.buffer(d.vertices), ctx.buffer(d.facing));
            engine::cmd_dispatch_compute(cmd, kernels.facing(), set, &fp, sizeof(fp),
                                         (fp.vertex_count + 63) / 64);
        });
    out.facing = fd.facing;

    const ClassifyPush cp{params.triangle_count, max_quads};
    struct ClassifyData {
        BufferHandle indices, facing, list;
    };
    const ClassifyData& cd = graph.add_pass<ClassifyData>(
        "contour.classify", engine::PassKind::Compute,
        [&](engine::PassBuilder& b, ClassifyData& d) {
            d.indices = b.read(inputs.indices, Access::StorageRead);
            d.facing = b.read(out.facing, Access::StorageRead);
            d.list = b.write(list, Access::StorageReadWrite);
        },
        [cp, &kernels](engine::PassContext& ctx, const ClassifyData& d) {
            const VkDescriptorSet set = kernels.classify_set(
                ctx.buffer(d.indices), ctx.buffer(d.facing), ctx.buffer(d.list));
            engine::cmd_dispatch_compute(ctx.command_buffer(), kernels.classify(), set, &cp,
                                         sizeof(cp), (cp.triangle_count + 63) / 64);
        });
    list = cd.list;

    ExtractPush ep{};
    ep.list_capacity = max_quads;
    ep.capacity = capacity;
    ep.extrusion = params.extrusion;
    for (int k = 0; k < 4; ++k) {
        ep.depth_row[k] = params.view[k][2];
    }
    ep.min_extrusion_px = params.min_extrusion_px;
    ep.pixel_scale = params.pixel_scale;
    ep.pixel_offset = params.pixel_offset;
    struct ExtractData {
        BufferHandle vertices, indices, facing, list, quads, args;
    };
    const ExtractData& ed = graph.add_pass<ExtractData>(
        "contour.extract", engine::PassKind::Compute,
        [&](engine::PassBuilder& b, ExtractData& d) {
            d.vertices = b.read(inputs.vertices, Access::StorageRead);
            d.indices = b.read(inputs.indices, Access::StorageRead);
            d.facing = b.read(out.facing, Access::StorageRead);
            d.list = b.read(list, Access::StorageRead);
            d.list = b.read(list, Access::Indirect);
            d.quads = b.write(out.quads, Access::StorageWrite);
            d.args = b.write(out.args, Access::StorageReadWrite);
        },
        [ep, &kernels](engine::PassContext& ctx, const ExtractData& d) {
            VkCommandBuffer cmd = ctx.command_buffer();
            const VkDescriptorSet set = kernels.extract_set(
                ctx.buffer(d.vertices), ctx.buffer(d.indices), ctx.buffer(d.quads),
                ctx.buffer(d.args), ctx.buffer(d.facing), ctx.buffer(d.list));
            engine::cmd_dispatch_compute_indirect(cmd, kernels.extract(), set, &ep, sizeof(ep),
                                                  ctx.buffer(d.list));
        });
    out.quads = ed.quads;
    out.args = ed.args;

    const DrawPush dp{params.view, params.projection};
    struct DrawData {
        BufferHandle quads, args;
        ImageHandle depth_buffer, contour_mask, contour_depth, contour_uv;
    };
    const DrawData& dd = graph.add_pass<DrawData>(
        "contour.draw", engine::PassKind::Graphics,
        [&](engine::PassBuilder& b, DrawData& d) {
            d.quads = b.read(out.quads, Access::Vertex);
            d.args = b.read(out.args, Access::Indirect);
            d.depth_buffer = b.write(inputs.depth_buffer, Access::DepthAttachment);
            d.contour_mask = b.write(out.contour_mask, Access::ColorAttachment);
            d.contour_depth = b.write(out.contour_depth, Access::ColorAttachment);
            d.contour_uv = b.write(out.contour_uv, Access::ColorAttachment);
        },
        [dp, &kernels](engine::PassContext& ctx, const DrawData& d) {
            VkCommandBuffer cmd = ctx.command_buffer();
            const VkExtent2D extent = ctx.image_extent(d.contour_mask);
            const VkClearColorValue zero{};
            VkClearColorValue no_margin{};
            no_margin.float32[1] = -1.0f; // (U, V) = (0, -1): no contour geometry
            const VkRenderingAttachmentInfo colours[3] = {
                colour(ctx.image_view(d.contour_mask), ctx.image_layout(d.contour_mask), &zero),
                colour(ctx.image_view(d.contour_depth), ctx.image_layout(d.contour_depth), &zero),
                colour(ctx.image_view(d.contour_uv), ctx.image_layout(d.contour_uv), &no_margin)};
            VkRenderingAttachmentInfo depth{};
            depth.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO;
            depth.imageView = ctx.image_view(d.depth_buffer);
            depth.imageLayout = ctx.image_layout(d.depth_buffer);
            depth.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
            // The quads write depth only so that overlapping margins resolve to the nearest
            // whatever order the extraction's atomics gave them; nothing reads it afterwards.
            depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
            engine::cmd_begin_rendering(cmd, extent, colours, &depth);
            const auto& q = kernels.quads();
            q.bind(cmd);
            vkCmdPushConstants(cmd, q.layout(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(dp), &dp);
            const VkBuffer vb = ctx.buffer(d.quads);
            const VkDeviceSize offset = 0;
            vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
            vkCmdDrawIndirect(cmd, ctx.buffer(d.args), 0, 1, sizeof(VkDrawIndirectCommand));
            vkCmdEndRendering(cmd);
        });
    out.contour_mask = dd.contour_mask;
    out.contour_depth = dd.contour_depth;
    out.contour_uv = dd.contour_uv;

    // The combined class mask and V depth; culled by the graph unless something reads them.
    struct ClassesData {
        ImageHandle depth, contour_mask, contour_depth, mask, v_depth;
    };
    const ClassesData& cl = graph.add_pass<ClassesData>(
        "contour.classes", engine::PassKind::Graphics,
        [&](engine::PassBuilder& b, ClassesData& d) {
            d.depth = b.read(inputs.depth, Access::Sampled);
            d.contour_mask = b.read(out.contour_mask, Access::Sampled);
            d.contour_depth = b.read(out.contour_depth, Access::Sampled);
            d.mask = b.write(out.mask, Access::ColorAttachment);
            d.v_depth = b.write(out.v_depth, Access::ColorAttachment);
        },
        [&kernels](engine::PassContext& ctx, const ClassesData& d) {
            VkCommandBuffer cmd = ctx.command_buffer();
            const VkExtent2D extent = ctx.image_extent(d.mask);
            const VkRenderingAttachmentInfo colours[2] = {
                colour(ctx.image_view(d.mask), ctx.image_layout(d.mask)),
                colour(ctx.image_view(d.v_depth), ctx.image_layout(d.v_depth))};
            const VkDescriptorSet set =
                kernels.classes_set(ctx.image_view(d.depth), ctx.image_view(d.contour_mask),
                                    ctx.image_view(d.contour_depth));
            engine::cmd_begin_rendering(cmd, extent, colours);
            const auto& p = kernels.classes();
            p.bind(cmd);
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.layout(), 0, 1, &set, 0,
                                    nullptr);
            vkCmdDraw(cmd, 3, 1, 0, 0);
            vkCmdEndRendering(cmd);
        });
    out.mask = cl.mask;
    out.v_depth = cl.v_depth;
    return out;
}

} // namespace ramus::passes
