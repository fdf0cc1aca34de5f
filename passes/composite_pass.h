#pragma once
// Illustrative compositing (DESIGN.md frame step 6; paper Sections 4.2-4.4): hatching (Eq. 5-9),
// isolines of U and V, depth-aware glow, contour margins (pseudo chroma-depth, dashes by U, arrow
// decals), surface decals, textures and stipple by (U, V), scalar colour maps, headlight shading;
// any combination per render.
//
// add_composite_pass ("composite", compute, composite.comp, 64x1 workgroups):
//   Reads:  normal, depth, U attribute, scalar (mask_depth_pass), contour depth, contour_uv
//           (contour_pass), seeds + keys (jfa_pass); all storage. V is computed from the seed and
//           its key as v_resolve_pass computes it, or, with CompositeParams::v_from_image, read
//           from a V image (the coherent V).
//   Writes: "composite" (RGBA8_UNORM, display-encoded with gamma 2 like the shade pass; alpha 1
//           on the structure, the background alpha elsewhere, raised by the glow)
// With a region (CompositeParams::region) the frame is first cleared to the background colour
// ("composite.clear", a transfer) and the pass covers the region only.
// The texture (RGBA8, sampled with repeat) is owned by CompositeKernels, not by the graph.
#include "engine/core/pixel_region.h"
#include "engine/graph/render_graph.h"
#include "engine/vulkan/buffer.h"
#include "engine/vulkan/descriptors.h"
#include "engine/vulkan/handle.h"
#include "engine/vulkan/image.h"
#include "engine/vulkan/pipeline.h"
#include "shaders/common/style_bits.h"

#include <array>
#include <compare>
#include <cstdint>
#include <map>
#include <span>
#include <string>

#include <glm/glm.hpp>

namespace ramus::engine {
class Context;
}

namespace ramus::passes {

inline constexpr VkFormat kCompositeFormat = VK_FORMAT_R8G8B8A8_UNORM;

/// Style bits (combine with |); the values come from shaders/common/style_bits.h, which the
/// shader includes too.
enum StyleBits : std::uint32_t {
    kStyleUv = RAMUS_STYLE_UV, ///< fract(U / period), fract(V / period) as red/green (Fig. 7)
    kStyleU = RAMUS_STYLE_U,   ///< U through the colour map (Fig. 1)
    kStyleV = RAMUS_STYLE_V,   ///< V through the colour map (Fig. 5)
    kStyleIsolines = RAMUS_STYLE_ISOLINES, ///< isolines of U, V (world spacing), the glow metric
    kStyleHatching = RAMUS_STYLE_HATCHING, ///< Eq. 5-9 (Figs. 10, 11, 12)
    kStyleGlow = RAMUS_STYLE_GLOW,         ///< depth-aware background glow (Figs. 9, 10)
    kStyleContour = RAMUS_STYLE_CONTOUR,   ///< contour margin (Figs. 14 top, 15, 16, 17)
    kStyleDecals = RAMUS_STYLE_DECALS,     ///< arrows on the surface by (U, V) (Fig. 14 bottom)
    kStyleTexture = RAMUS_STYLE_TEXTURE,   ///< RGBA texture by (U, V) (Fig. 23)
    kStyleStipple = RAMUS_STYLE_STIPPLE,   ///< stipple dots by (U, V) (Fig. 21)
    kStyleScalar = RAMUS_STYLE_SCALAR, ///< per-vertex scalar colour map, unshaded, legend (Fig. 17)
    /// One colour per vessel-tree branch (the scalar holds branch ids, rastered flat), shaded.
    kStyleBranches = RAMUS_STYLE_BRANCHES,
};

enum class ColourMap : std::uint32_t {
    Viridis = RAMUS_COLOUR_MAP_VIRIDIS,
    Inferno = RAMUS_COLOUR_MAP_INFERNO,
    Coolwarm = RAMUS_COLOUR_MAP_COOLWARM
};

/// Paper 4.3; defaults give visible strokes on a tube of radius ~1 world unit (the frame derives
/// f and l from the mesh and the camera: passes/frame/style_settings.h).
struct HatchingStyle {
    float frequency = 4.0f;        ///< f: strokes per unit of U (world units)
    float width = 0.1f;            ///< w of Eq. 7 (>= 0; larger: thinner, lighter strokes)
    float length = 2.5f;           ///< l of Eq. 8, world units of V from the contour (> 0)
    float falloff = 2.0f;          ///< s of Eq. 8 (> 0)
    std::uint32_t layers = 2;      ///< overlaid stroke sets (1..8)
    float layer_offset = 0.5f;     ///< offset between layers, in bins
    float tilt = 0.3f;             ///< o = o_k + tilt * V (Fig. 11 right); 0: strokes along U
    std::uint32_t seed = 1;        ///< pseudo-random seed of r_i1, r_i2
    float length_variation = 0.6f; ///< a_l in [0, 1]: l (1 + a_l (2 r1 - 1))
    float width_variation = 0.5f;  ///< a_w in [0, 1]: w mixed towards r2
    bool scalar_drives_variation = false; ///< variation scaled by the scalar (Fig. 12)
    /// Opacity of the strokes: the displayed (gamma-encoded) colour goes to the ink colour by
    /// (1 - h) ink; at 1 a black ink scales it by the paper's intensity h (Eq. 9).
    float ink = 1.0f;
};

struct ContourStyle {
    /// Margin width on the mesh from the silhouette inwards: pixels (screen) or world units.
    float width = 6.0f;
    bool world_width = false;
    bool chroma_depth = true;              ///< red near -> blue far over [near, far] (Figs. 16, 17)
    float near_depth = 0.0f;               ///< linear view depth of red (set by the frame)
    float far_depth = 1.0f;                ///< linear view depth of blue
    glm::vec3 colour{0.05f, 0.05f, 0.05f}; ///< linear margin colour without chroma-depth
    bool dashed = false;                   ///< dashes along U (Fig. 15)
    float dash_spacing = 0.5f;             ///< world units of U per dash period
    float dash_duty = 0.5f;                ///< drawn fraction of each period, (0, 1]
    bool dash_follows_scalar = false;      ///< spacing * mix(1, dash_scalar_factor, scalar)
    float dash_scalar_factor = 0.25f;
    bool arrows = false;        ///< arrow decals along grad U in the margin (Fig. 14 top)
    float arrow_spacing = 1.0f; ///< world units of U per arrow
};

struct CompositeParams {
    std::uint32_t styles = kStyleHatching;
    bool shading = true;                          ///< headlight Blinn-Phong; false: flat albedo
    glm::vec3 base_colour{0.70f, 0.12f, 0.10f};   ///< linear surface albedo
    glm::vec4 background{1.0f, 1.0f, 1.0f, 1.0f}; ///< linear RGB + alpha
    glm::vec3 ink{0.02f, 0.02f, 0.03f};           ///< linear colour of lines, strokes, dots
    float ambient = 0.18f;
    float specular = 0.25f;
    ColourMap colour_map = ColourMap::Viridis;
    // Camera (filled by the frame): tan of half the field of view, and d_p = scale * z + offset
    // (passes/v_resolve_pass.h PixelScale), the key encoding of the JFA (JfaOutputs).
    float tan_half_fov_x = 0.0f, tan_half_fov_y = 0.0f;
    float pixel_scale = 0.0f, pixel_offset = 0.0f;
    float key_depth_ref = 1.0f, key_exponent = 3.0f;
    // uv / u / v
    float u_period = 1.0f, v_period = 0.25f; ///< world units per colour repeat (uv)
    float u_max = 1.0f, v_max = 1.0f;        ///< colour map range [0, max] of u and v
    // isolines
    float u_spacing = 0.5f, v_spacing = 0.1f; ///< world units between lines
    float line_width = 1.5f;                  ///< pixels
    float glow_line_spacing = 0.0f;           ///< pixels of the glow metric; 0: none
    HatchingStyle hatching;
    // glow: radius (pixels) at depth key_depth_ref; the metric uses a = key_exponent.
    float glow_radius = 24.0f;
    float glow_strength = 1.0f;
    glm::vec3 glow_colour{0.15f, 0.35f, 0.85f};
    ContourStyle contour;
    // decals on the surface: one arrow per cell of (decal_u, decal_v) world units.
    float decal_u = 1.0f, decal_v = 0.5f;
    glm::vec3 decal_colour{0.95f, 0.85f, 0.10f};
    // texture: world units per repeat along U and V; opacity.
    float texture_u = 1.0f, texture_v = 0.5f, texture_opacity = 1.0f;
    // stipple: cell spacing (world) and dot size (1: dots touch at full darkness).
    float stipple_spacing = 0.06f, stipple_size = 1.0f;
    // scalar: colour map range and legend bar (labelled with max, mid and min, legend_label).
    float scalar_min = 0.0f, scalar_max = 1.0f;
    bool legend = true;
    /// The pixels composited; every other pixel is the plain background. It must hold every
    /// surface and contour pixel (the frame passes the JFA's region). Ignored (the whole frame)
    /// with the glow or the scalar legend, which draw on the background.
    engine::PixelRegion region;
    /// V is read from CompositeInputs::v instead of computed from the seeds (the contour margins,
    /// the glow and the line widths keep the seeds').
    bool v_from_image = false;
};

/// The scalar legend's label of a value: printf %.3g (fewer digits while longer than 8
/// characters), exponent marker 'E', e.g. "0.00198", "1.5E+04", "-12.5".
std::string legend_label(float value);
/// The label as the composite shader's font codes (shaders/common/style_font.glsl): 4 bits per
/// character, first in the lowest bits, 15 after the last.
std::uint32_t legend_label_codes(float value);

/// Throws engine::Error naming the first invalid parameter (non-finite, non-positive spacing,
/// layers outside 1..8, ...).
void validate_composite_params(const CompositeParams& params);

/// composite.comp's bindings: the storage images it reads (0..8, CompositeInputs' order), then
/// the texture, the output and the uniforms.
inline constexpr std::uint32_t kCompositeInputImages = 9;
inline constexpr std::uint32_t kTextureBinding = 9, kOutputBinding = 10, kUniformBinding = 11;

/// What selects a composite pipeline: composite.comp's specialization constants (bits of
/// shaders/common/style_bits.h). Each shape is its own pipeline, with the code of the styles it
/// leaves out compiled away.
struct CompositeShape {
    std::uint32_t styles = 0;
    std::uint32_t shading = 1;
    std::uint32_t colour_map = 0;
    std::uint32_t contour = 0;      ///< RAMUS_CONTOUR_* of params.contour
    std::uint32_t v_from_image = 0; ///< params.v_from_image
    auto operator<=>(const CompositeShape&) const = default;
};

CompositeShape composite_shape(const CompositeParams& params);

/// Pipelines, the uniform ring, the texture and descriptor pools; created once per Context and
/// outliving the graphs that use it. At most kFramesInFlight recorded frames may be pending.
class CompositeKernels {
public:
    static constexpr std::uint32_t kFramesInFlight = 3;
    explicit CompositeKernels(engine::Context& context);
    CompositeKernels(const CompositeKernels&) = delete;
    CompositeKernels& operator=(const CompositeKernels&) = delete;

    /// Replaces the texture (RGBA8, rows top first, width*height*4 bytes; display-encoded).
    /// Waits for the device. Throws engine::Error for a size mismatch or a zero size.
    void set_texture(std::uint32_t width, std::uint32_t height, std::span<const std::uint8_t> rgba);

    // Used by the pass callbacks.
    void begin_frame();
    VkDescriptorSet composite_set(const std::array<VkImageView, kCompositeInputImages + 1>& views,
                                  const void* uniforms, std::size_t bytes);
    /// The pipeline of a shape, compiled on first use (an LLVM compile on lavapipe).
    const engine::Pipeline& composite(const CompositeShape& shape);

private:
    engine::Context* context_;
    engine::UniqueSampler sampler_;
    engine::UniqueDescriptorSetLayout layout_;
    std::map<CompositeShape, engine::Pipeline> pipelines_;
    engine::Image texture_;
    std::array<engine::DescriptorPool, kFramesInFlight> pools_;
    std::array<engine::Buffer, kFramesInFlight> uniforms_;
    std::uint32_t frame_ = 0;
};

struct CompositeInputs {
    engine::ImageHandle normal, depth, u; ///< MaskDepthOutputs normal, depth, attribute
    engine::ImageHandle v_depth; ///< ContourOutputs::contour_depth (read on contour pixels only)
    engine::ImageHandle seeds, keys; ///< JfaOutputs
    engine::ImageHandle scalar;      ///< MaskDepthOutputs::scalar (required: raster with one)
    engine::ImageHandle contour_uv;  ///< ContourOutputs::contour_uv
    /// V (R32F) where CompositeParams::v_from_image (e.g. the coherent V of v_coherent_pass.h);
    /// otherwise unused (may be invalid).
    engine::ImageHandle v;
};

/// Declares "composite" writing the new image "composite". Validates params (see above) and
/// throws engine::Error for non-positive field-of-view tangents or pixel scale.
engine::ImageHandle add_composite_pass(engine::RenderGraph& graph, CompositeKernels& kernels,
                                       const CompositeParams& params,
                                       const CompositeInputs& inputs);

} // namespace ramus::passes
