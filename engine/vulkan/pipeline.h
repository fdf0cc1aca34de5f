#pragma once
// Pipelines (move-only: the pipeline and its layout) and their builders. Graphics pipelines use
// dynamic rendering (no render passes); viewport and scissor are dynamic state.
//
//   Pipeline p = GraphicsPipelineBuilder()
//       .shaders("mesh.vert", "mesh.frag")
//       .vertex_binding(0, sizeof(Vertex)).vertex_attribute(0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0)
//       .color_formats({VK_FORMAT_R16G16B16A16_SFLOAT}).depth(VK_FORMAT_D32_SFLOAT, true, true)
//       .set_layout(layout).push_constants(VK_SHADER_STAGE_VERTEX_BIT, 64)
//       .build(context);
#include "engine/vulkan/handle.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace ramus::engine {

class Context;

class Pipeline {
public:
    Pipeline() = default;
    Pipeline(UniquePipeline pipeline, UniquePipelineLayout layout, VkPipelineBindPoint bind_point)
        : pipeline_(std::move(pipeline)), layout_(std::move(layout)), bind_point_(bind_point) {}
    VkPipeline handle() const noexcept { return pipeline_.get(); }
    VkPipelineLayout layout() const noexcept { return layout_.get(); }
    VkPipelineBindPoint bind_point() const noexcept { return bind_point_; }
    void bind(VkCommandBuffer cmd) const { vkCmdBindPipeline(cmd, bind_point_, pipeline_.get()); }
    explicit operator bool() const noexcept { return static_cast<bool>(pipeline_); }

private:
    UniquePipeline pipeline_;
    UniquePipelineLayout layout_;
    VkPipelineBindPoint bind_point_ = VK_PIPELINE_BIND_POINT_GRAPHICS;
};

/// Records one compute dispatch: binds `pipeline` and `set` (set 0), pushes `push_bytes` of
/// `push` (if any) to the compute stage and dispatches groups_x x groups_y x 1 workgroups.
void cmd_dispatch_compute(VkCommandBuffer cmd, const Pipeline& pipeline, VkDescriptorSet set,
                          const void* push, std::uint32_t push_bytes, std::uint32_t groups_x,
                          std::uint32_t groups_y = 1);

/// As cmd_dispatch_compute, with the workgroup counts read by the device from a
/// VkDispatchIndirectCommand at `offset` in `args` (written by an earlier pass).
void cmd_dispatch_compute_indirect(VkCommandBuffer cmd, const Pipeline& pipeline,
                                   VkDescriptorSet set, const void* push, std::uint32_t push_bytes,
                                   VkBuffer args, VkDeviceSize offset = 0);

/// Begins dynamic rendering over the whole `extent` into `colours` (and `depth`, if any) and sets
/// the viewport and scissor, the dynamic state of every graphics pipeline here, to that extent.
void cmd_begin_rendering(VkCommandBuffer cmd, VkExtent2D extent,
                         std::span<const VkRenderingAttachmentInfo> colours,
                         const VkRenderingAttachmentInfo* depth = nullptr);

/// One specialization constant (32-bit value).
struct SpecializationConstant {
    std::uint32_t id = 0;
    std::uint32_t value = 0;
};

class GraphicsPipelineBuilder {
public:
    /// Embedded shader names (shaders/shader_registry.h); fragment may be empty (depth only).
    GraphicsPipelineBuilder& shaders(std::string vertex, std::string fragment);
    GraphicsPipelineBuilder& vertex_binding(std::uint32_t binding, std::uint32_t stride);
    GraphicsPipelineBuilder& vertex_attribute(std::uint32_t location, std::uint32_t binding,
                                              VkFormat format, std::uint32_t offset);
    GraphicsPipelineBuilder& topology(VkPrimitiveTopology topology);
    GraphicsPipelineBuilder& cull(VkCullModeFlags mode, VkFrontFace front);
    GraphicsPipelineBuilder& color_formats(std::vector<VkFormat> formats);
    /// Depth attachment format, test and write enables, compare op.
    GraphicsPipelineBuilder& depth(VkFormat format, bool test, bool write,
                                   VkCompareOp compare = VK_COMPARE_OP_LESS);
    /// Straight alpha blending on every colour attachment (default: no blending).
    GraphicsPipelineBuilder& alpha_blend(bool on);
    GraphicsPipelineBuilder& set_layout(VkDescriptorSetLayout layout);
    GraphicsPipelineBuilder& push_constants(VkShaderStageFlags stages, std::uint32_t size);
    GraphicsPipelineBuilder& specialize(SpecializationConstant constant);
    Pipeline build(Context& context) const;

private:
    std::string vertex_, fragment_;
    std::vector<VkVertexInputBindingDescription> bindings_;
    std::vector<VkVertexInputAttributeDescription> attributes_;
    VkPrimitiveTopology topology_ = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkCullModeFlags cull_ = VK_CULL_MODE_NONE;
    VkFrontFace front_ = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    std::vector<VkFormat> color_formats_;
    VkFormat depth_format_ = VK_FORMAT_UNDEFINED;
    bool depth_test_ = false, depth_write_ = false;
    VkCompareOp depth_compare_ = VK_COMPARE_OP_LESS;
    bool blend_ = false;
    std::vector<VkDescriptorSetLayout> set_layouts_;
    VkShaderStageFlags push_stages_ = 0;
    std::uint32_t push_size_ = 0;
    std::vector<SpecializationConstant> constants_;
};

class ComputePipelineBuilder {
public:
    ComputePipelineBuilder& shader(std::string name);
    ComputePipelineBuilder& set_layout(VkDescriptorSetLayout layout);
    ComputePipelineBuilder& push_constants(std::uint32_t size);
    /// E.g. local_size_x_id constants (maintenance4 is enabled for LocalSizeId).
    ComputePipelineBuilder& specialize(SpecializationConstant constant);
    Pipeline build(Context& context) const;

private:
    std::string shader_;
    std::vector<VkDescriptorSetLayout> set_layouts_;
    std::uint32_t push_size_ = 0;
    std::vector<SpecializationConstant> constants_;
};

} // namespace ramus::engine
