#pragma once
// Shade pass: a simple headlight Blinn-Phong image (specular exponent 32) of the mask/depth
// G-buffer (the first shaded output, before the illustrative compositing).
//
// Reads:  normal (storage read, RGBA16F), depth (storage read, R32F linear view depth),
//         attribute (storage read, R32F)
// Writes: shaded (storage write, frame-relative RGBA8_UNORM, colour encoded with gamma 2 (≈ sRGB);
//         background pixels = background colour)
// Queue: compute. Shader: shade.comp (64x1 workgroups, the fastest shape on lavapipe).
#include "engine/graph/render_graph.h"
#include "engine/vulkan/descriptors.h"
#include "engine/vulkan/handle.h"
#include "engine/vulkan/pipeline.h"

#include <array>
#include <cstdint>
#include <map>

#include <glm/glm.hpp>

namespace ramus::engine {
class Context;
}

namespace ramus::passes {

inline constexpr VkFormat kShadedFormat = VK_FORMAT_R8G8B8A8_UNORM;

struct ShadeParams {
    glm::vec3 base_colour{0.70f, 0.12f, 0.10f};   ///< linear RGB of the surface
    glm::vec4 background{1.0f, 1.0f, 1.0f, 1.0f}; ///< linear RGB + alpha of the background
    /// tan of half the horizontal / vertical field of view (engine::CameraMatrices).
    float tan_half_fov_x = 0.0f;
    float tan_half_fov_y = 0.0f;
    /// Colour the surface by the attribute with a diverging ramp over [min, max].
    bool colour_by_attribute = false;
    float attribute_min = 0.0f;
    float attribute_max = 1.0f;
    float ambient = 0.18f;
    float specular = 0.25f;
};

struct ShadeInputs {
    engine::ImageHandle normal;
    engine::ImageHandle depth;
    engine::ImageHandle attribute;
};

/// Pipeline and descriptors, created once per Context; must outlive the graphs that use it.
/// Descriptor sets are cached per combination of image views (new views after a resize get a
/// new set; the pool is recycled after waiting for the device when it fills up).
class ShadeKernels {
public:
    explicit ShadeKernels(engine::Context& context);
    ShadeKernels(const ShadeKernels&) = delete;
    ShadeKernels& operator=(const ShadeKernels&) = delete;

    const engine::Pipeline& pipeline() const noexcept { return pipeline_; }
    VkDescriptorSet descriptor_set(const std::array<VkImageView, 4>& views);

private:
    static constexpr std::uint32_t kMaxSets = 32;
    engine::Context* context_;
    engine::UniqueDescriptorSetLayout layout_;
    engine::Pipeline pipeline_;
    engine::DescriptorPool pool_;
    std::map<std::array<VkImageView, 4>, VkDescriptorSet> sets_;
};

/// Declares the compute pass "shade" writing the new image "shaded". Throws engine::Error for
/// non-positive field-of-view tangents.
engine::ImageHandle add_shade_pass(engine::RenderGraph& graph, ShadeKernels& kernels,
                                   const ShadeParams& params, const ShadeInputs& inputs);

} // namespace ramus::passes
