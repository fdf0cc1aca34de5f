#include "engine/vulkan/pipeline.h"

#include "engine/core/error.h"
#include "engine/vulkan/context.h"
#include "engine/vulkan/shader_module.h"

namespace ramus::engine {
namespace {

struct Specialization {
    std::vector<VkSpecializationMapEntry> entries;
    std::vector<std::uint32_t> data;
    VkSpecializationInfo info{};

    explicit Specialization(const std::vector<SpecializationConstant>& constants) {
        for (const SpecializationConstant& c : constants) {
            entries.push_back({c.id, static_cast<std::uint32_t>(data.size() * 4), 4});
            data.push_back(c.value);
        }
        info.mapEntryCount = static_cast<std::uint32_t>(entries.size());
        info.pMapEntries = entries.data();
        info.dataSize = data.size() * 4;
        info.pData = data.data();
    }
    const VkSpecializationInfo* get() const { return entries.empty() ? nullptr : &info; }
};

UniquePipelineLayout make_layout(Context& context, const std::vector<VkDescriptorSetLayout>& sets,
                                 VkShaderStageFlags push_stages, std::uint32_t push_size) {
    VkPushConstantRange range{push_stages, 0, push_size};
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    info.setLayoutCount = static_cast<std::uint32_t>(sets.size());
    info.pSetLayouts = sets.data();
    info.pushConstantRangeCount = push_size > 0 ? 1 : 0;
    info.pPushConstantRanges = &range;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    RAMUS_VK_CHECK(vkCreatePipelineLayout(context.device(), &info, nullptr, &layout));
    return UniquePipelineLayout(context.device(), layout);
}

} // namespace

GraphicsPipelineBuilder& GraphicsPipelineBuilder::shaders(std::string vertex,
                                                          std::string fragment) {
    vertex_ = std::move(vertex);
    fragment_ = std::move(fragment);
    return *this;
}
GraphicsPipelineBuilder& GraphicsPipelineBuilder::vertex_binding(std::uint32_t binding,
                                                                 std::uint32_t stride) {
    bindings_.push_back({binding, stride, VK_VERTEX_INPUT_RATE_VERTEX});
    return *this;
}
GraphicsPipelineBuilder& GraphicsPipelineBuilder::vertex_attribute(std::uint32_t location,
                                                                   std::uint32_t binding,
                                                                   VkFormat format,
                                                                   std::uint32_t offset) {
    attributes_.push_back({location, binding, format, offset});
    return *this;
}
GraphicsPipelineBuilder& GraphicsPipelineBuilder::topology(VkPrimitiveTopology topology) {
    topology_ = topology;
    return *this;
}
GraphicsPipelineBuilder& GraphicsPipelineBuilder::cull(VkCullModeFlags mode, VkFrontFace front) {
    cull_ = mode;
    front_ = front;
    return *this;
}
GraphicsPipelineBuilder& GraphicsPipelineBuilder::color_formats(std::vector<VkFormat> formats) {
    color_formats_ = std::move(formats);
    return *this;
}
GraphicsPipelineBuilder& GraphicsPipelineBuilder::depth(VkFormat format, bool test, bool write,
                                                        VkCompareOp compare) {
    depth_format_ = format;
    depth_test_ = test;
    depth_write_ = write;
    depth_compare_ = compare;
    return *this;
}
GraphicsPipelineBuilder& GraphicsPipelineBuilder::alpha_blend(bool on) {
    blend_ = on;
    return *this;
}
GraphicsPipelineBuilder& GraphicsPipelineBuilder::set_layout(VkDescriptorSetLayout layout) {
    set_layouts_.push_back(layout);
    return *this;
}
GraphicsPipelineBuilder& GraphicsPipelineBuilder::push_constants(VkShaderStageFlags stages,
                                                                 std::uint32_t size) {
    push_stages_ = stages;
    push_size_ = size;
    return *this;
}
GraphicsPipelineBuilder& GraphicsPipelineBuilder::specialize(SpecializationConstant constant) {
    constants_.push_back(constant);
    return *this;
}

Pipeline GraphicsPipelineBuilder::build(Context& context) const {
    if (vertex_.empty()) {
        throw Error("graphics pipeline without a vertex shader");
    }
    UniqueShaderModule vs = create_shader_module(context, vertex_);
    UniqueShaderModule fs;
    if (!fragment_.empty()) {
        fs = create_shader_module(context, fragment_);
    }
    const Specialization spec(constants_);
    std::vector<VkPipelineShaderStageCreateInfo> stages;
    VkPipelineShaderStageCreateInfo stage{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    stage.stage = VK_SHADER_STAGE_VERTEX_BIT;
    stage.module = vs.get();
    stage.pName = "main";
    stage.pSpecializationInfo = spec.get();
    stages.push_back(stage);
    if (fs) {
        stage.stage = VK_SHADER_STAGE_FRAGMENT_BIT;
        stage.module = fs.get();
        stages.push_back(stage);
    }

    VkPipelineVertexInputStateCreateInfo vertex_input{
        VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    vertex_input.vertexBindingDescriptionCount = static_cast<std::uint32_t>(bindings_.size());
    vertex_input.pVertexBindingDescriptions = bindings_.data();
    vertex_input.vertexAttributeDescriptionCount = static_cast<std::uint32_t>(attributes_.size());
    vertex_input.pVertexAttributeDescriptions = attributes_.data();
    VkPipelineInputAssemblyStateCreateInfo assembly{
        VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = topology_;
    VkPipelineViewportStateCreateInfo viewport{
        VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{
        VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = cull_;
    raster.frontFace = front_;
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{
        VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineDepthStencilStateCreateInfo depth{
        VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    depth.depthTestEnable = depth_test_;
    depth.depthWriteEnable = depth_write_;
    depth.depthCompareOp = depth_compare_;
    std::vector<VkPipelineColorBlendAttachmentState> blends(color_formats_.size());
    for (VkPipelineColorBlendAttachmentState& b : blends) {
        b.blendEnable = blend_;
        b.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
        b.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
        b.colorBlendOp = VK_BLEND_OP_ADD;
        b.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
        b.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
        b.alphaBlendOp = VK_BLEND_OP_ADD;
        b.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                           VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
    }
    VkPipelineColorBlendStateCreateInfo blend{
        VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = static_cast<std::uint32_t>(blends.size());
    blend.pAttachments = blends.data();
    const VkDynamicState dynamic_states[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamic_states;
    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = static_cast<std::uint32_t>(color_formats_.size());
    rendering.pColorAttachmentFormats = color_formats_.data();
    rendering.depthAttachmentFormat = depth_format_;

    UniquePipelineLayout layout = make_layout(context, set_layouts_, push_stages_, push_size_);
    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    info.pNext = &rendering;
    info.stageCount = static_cast<std::uint32_t>(stages.size());
    info.pStages = stages.data();
    info.pVertexInputState = &vertex_input;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = layout.get();
    VkPipeline pipeline = VK_NULL_HANDLE;
    RAMUS_VK_CHECK(
        vkCreateGraphicsPipelines(context.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
    return Pipeline(UniquePipeline(context.device(), pipeline), std::move(layout),
                    VK_PIPELINE_BIND_POINT_GRAPHICS);
}

ComputePipelineBuilder& ComputePipelineBuilder::shader(std::string name) {
    shader_ = std::move(name);
    return *this;
}
ComputePipelineBuilder& ComputePipelineBuilder::set_layout(VkDescriptorSetLayout layout) {
    set_layouts_.push_back(layout);
    return *this;
}
ComputePipelineBuilder& ComputePipelineBuilder::push_constants(std::uint32_t size) {
    push_size_ = size;
    return *this;
}
ComputePipelineBuilder& ComputePipelineBuilder::specialize(SpecializationConstant constant) {
    constants_.push_back(constant);
    return *this;
}

Pipeline ComputePipelineBuilder::build(Context& context) const {
    UniqueShaderModule module = create_shader_module(context, shader_);
    const Specialization spec(constants_);
    UniquePipelineLayout layout =
        make_layout(context, set_layouts_, VK_SHADER_STAGE_COMPUTE_BIT, push_size_);
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = module.get();
    info.stage.pName = "main";
    info.stage.pSpecializationInfo = spec.get();
    info.layout = layout.get();
    VkPipeline pipeline = VK_NULL_HANDLE;
    RAMUS_VK_CHECK(
        vkCreateComputePipelines(context.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
    return Pipeline(UniquePipeline(context.device(), pipeline), std::move(layout),
                    VK_PIPELINE_BIND_POINT_COMPUTE);
}

namespace {
void bind_compute(VkCommandBuffer cmd, const Pipeline& pipeline, VkDescriptorSet set,
                  const void* push, std::uint32_t push_bytes) {
    pipeline.bind(cmd);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout(), 0, 1, &set, 0,
                            nullptr);
    if (push_bytes > 0) {
        vkCmdPushConstants(cmd, pipeline.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, push_bytes,
                           push);
    }
}
} // namespace

void cmd_begin_rendering(VkCommandBuffer cmd, VkExtent2D extent,
                         std::span<const VkRenderingAttachmentInfo> colours,
                         const VkRenderingAttachmentInfo* depth) {
    VkRenderingInfo rendering{};
    rendering.sType = VK_STRUCTURE_TYPE_RENDERING_INFO;
    rendering.renderArea = {{0, 0}, extent};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = static_cast<std::uint32_t>(colours.size());
    rendering.pColorAttachments = colours.data();
    rendering.pDepthAttachment = depth;
    vkCmdBeginRendering(cmd, &rendering);
    const VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
}

void cmd_dispatch_compute(VkCommandBuffer cmd, const Pipeline& pipeline, VkDescriptorSet set,
                          const void* push, std::uint32_t push_bytes, std::uint32_t groups_x,
                          std::uint32_t groups_y) {
    bind_compute(cmd, pipeline, set, push, push_bytes);
    vkCmdDispatch(cmd, groups_x, groups_y, 1);
}

void cmd_dispatch_compute_indirect(VkCommandBuffer cmd, const Pipeline& pipeline,
                                   VkDescriptorSet set, const void* push, std::uint32_t push_bytes,
                                   VkBuffer args, VkDeviceSize offset) {
    bind_compute(cmd, pipeline, set, push, push_bytes);
    vkCmdDispatchIndirect(cmd, args, offset);
}

} // namespace ramus::engine
