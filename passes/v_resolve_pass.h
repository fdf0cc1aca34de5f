#pragma once
// V resolve (DESIGN.md frame step 5, paper Eq. 4): V = (pixel distance to the chosen contour
// seed) x d_p, d_p the world-space size of one pixel at the seed's linear depth z, so (U, V) is
// isotropic and V is in world units.
//
// Reads:  seeds (storage, R32_UINT packed seed coordinates from add_jfa_pass)
//         keys  (storage, R32_SFLOAT from add_jfa_pass; -key at a seed is its depth)
// Writes: v     ("v", R32_SFLOAT; 0 on contour pixels, +inf where no seed is eligible)
// Queue:  compute. Shader: v_resolve.comp (64x1 workgroups).
#include "engine/graph/render_graph.h"
#include "engine/vulkan/descriptors.h"
#include "engine/vulkan/handle.h"
#include "engine/vulkan/pipeline.h"

#include <array>
#include <cstdint>

namespace ramus::engine {
class Context;
}

namespace ramus::passes {

/// d_p = scale * z + offset for a pixel at linear view depth z.
struct PixelScale {
    float scale = 0.0f;
    float offset = 0.0f;
};

/// Perspective camera with vertical field of view fovy (radians) and an image height in
/// pixels: d_p = 2 tan(fovy / 2) / height * z.
PixelScale perspective_pixel_scale(float fovy_radians, std::uint32_t height);
/// Orthographic camera showing view_height world units over height pixels: d_p constant.
PixelScale orthographic_pixel_scale(float view_height, std::uint32_t height);

struct VResolveParams {
    VkExtent2D extent{0, 0}; ///< the frame size the graph is compiled with
    PixelScale pixel_scale{};
    /// The JFA's key encoding (JfaOutputs::key_depth_ref, key_exponent): keys hold
    /// w(z) = (z / depth_ref)^(2 exponent), or z for exponent 0.
    float key_depth_ref = 1.0f;
    float key_exponent = 3.0f;
};

struct VResolveInputs {
    engine::ImageHandle seeds;
    engine::ImageHandle keys;
};

struct VResolveOutputs {
    engine::ImageHandle v;
};

/// Pipeline and descriptor pools, created once per Context (see JfaKernels for the frame ring).
class VResolveKernels {
public:
    static constexpr std::uint32_t kFramesInFlight = 3;
    explicit VResolveKernels(engine::Context& context);
    VResolveKernels(const VResolveKernels&) = delete;
    VResolveKernels& operator=(const VResolveKernels&) = delete;

    VkDescriptorSet next_set(VkImageView seeds, VkImageView keys, VkImageView v);
    const engine::Pipeline& pipeline() const { return pipeline_; }

private:
    engine::Context* context_;
    engine::UniqueDescriptorSetLayout layout_;
    engine::Pipeline pipeline_;
    std::array<engine::DescriptorPool, kFramesInFlight> pools_;
    std::uint32_t frame_ = 0;
};

/// Throws engine::Error for a zero extent or a non-finite / negative pixel scale.
VResolveOutputs add_v_resolve_pass(engine::RenderGraph& graph, VResolveKernels& kernels,
                                   const VResolveParams& params, const VResolveInputs& inputs);

} // namespace ramus::passes
