#include "passes/composite_pass.h"

#include "engine/core/error.h"
#include "engine/vulkan/context.h"
#include "engine/vulkan/sampler.h"
#include "engine/vulkan/transfer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

namespace ramus::passes {
namespace {

using engine::Access;
using engine::ImageHandle;

// Mirrors the Params block of shaders/composite.comp (std140: vec4 slots only).
struct CompositeUniforms {
    glm::vec4 base_colour, background, camera, jfa, glow_colour, uv_map, isolines;
    glm::vec4 hatch0, hatch1, hatch2, contour0, contour1, contour_colour, decal, decal_colour;
    glm::vec4 tex, stipple, scalar, ink;
    std::uint32_t legend_text[4]; // max, mid, min labels (legend_label_codes)
    std::int32_t region[4];       // x, y, width, height of the pixels composited
};
static_assert(sizeof(CompositeUniforms) == 21 * 16);
static_assert((kStyleUv | kStyleU | kStyleV | kStyleIsolines | kStyleHatching | kStyleGlow |
               kStyleContour | kStyleDecals | kStyleTexture | kStyleStipple | kStyleScalar |
               kStyleBranches) == RAMUS_STYLE_ALL,
              "StyleBits must name every bit of RAMUS_STYLE_ALL");

void require(bool ok, const char* what) {
    if (!ok) {
        throw engine::Error(std::string("composite: ") + what);
    }
}

bool finite(float x) {
    return std::isfinite(x);
}

bool positive(float x) {
    return std::isfinite(x) && x > 0.0f;
}

CompositeUniforms pack(const CompositeParams& p) {
    const HatchingStyle& h = p.hatching;
    const ContourStyle& c = p.contour;
    CompositeUniforms u{};
    u.base_colour = glm::vec4(p.base_colour, p.ambient);
    u.background = p.background;
    u.camera = {p.tan_half_fov_x, p.tan_half_fov_y, p.pixel_scale, p.pixel_offset};
    u.jfa = {p.key_depth_ref, 2.0f * p.key_exponent, p.glow_radius, p.glow_strength};
    u.glow_colour = glm::vec4(p.glow_colour, p.specular);
    u.uv_map = {p.u_period, p.v_period, p.u_max, p.v_max};
    u.isolines = {p.u_spacing, p.v_spacing, p.line_width, p.glow_line_spacing};
    u.hatch0 = {h.frequency, h.width, h.length, h.falloff};
    u.hatch1 = {float(h.layers), h.layer_offset, h.tilt, float(h.seed)};
    u.hatch2 = {h.length_variation, h.width_variation, h.scalar_drives_variation ? 1.0f : 0.0f,
                h.ink};
    u.contour0 = {c.width, c.near_depth, c.far_depth, c.dash_spacing};
    u.contour1 = {c.dash_duty, c.dash_scalar_factor, c.arrow_spacing, 0.0f};
    u.contour_colour = glm::vec4(c.colour, 1.0f);
    u.decal = {p.decal_u, p.decal_v, 0.0f, 0.0f};
    u.decal_colour = glm::vec4(p.decal_colour, 1.0f);
    u.tex = {p.texture_u, p.texture_v, p.texture_opacity, 0.0f};
    u.stipple = {p.stipple_spacing, p.stipple_size, 0.0f, 0.0f};
    u.scalar = {p.scalar_min, p.scalar_max, p.legend ? 1.0f : 0.0f, 0.0f};
    u.ink = glm::vec4(p.ink, 1.0f);
    u.legend_text[0] = legend_label_codes(p.scalar_max);
    u.legend_text[1] = legend_label_codes(0.5f * (p.scalar_min + p.scalar_max));
    u.legend_text[2] = legend_label_codes(p.scalar_min);
    u.legend_text[3] = 0xffffffffu;
    return u;
}

} // namespace

CompositeShape composite_shape(const CompositeParams& p) {
    const ContourStyle& c = p.contour;
    CompositeShape shape;
    shape.styles = p.styles;
    shape.shading = p.shading ? 1u : 0u;
    shape.colour_map = static_cast<std::uint32_t>(p.colour_map);
    shape.contour |= c.chroma_depth ? RAMUS_CONTOUR_CHROMA : 0;
    shape.contour |= c.dashed ? RAMUS_CONTOUR_DASHES : 0;
    shape.contour |= c.arrows ? RAMUS_CONTOUR_ARROWS : 0;
    shape.contour |= c.world_width ? RAMUS_CONTOUR_WORLD : 0;
    shape.contour |= c.dash_follows_scalar ? RAMUS_CONTOUR_DASH_SCALAR : 0;
    shape.v_from_image = p.v_from_image ? 1u : 0u;
    return shape;
}

std::string legend_label(float value) {
    char buf[32];
    for (int digits = 3; digits >= 1; --digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, double(value));
        if (std::strlen(buf) <= 8) {
            break;
        }
    }
    std::string s(buf);
    for (char& c : s) {
        c = c == 'e' ? 'E' : c;
    }
    return s.substr(0, 8);
}

std::uint32_t legend_label_codes(float value) {
    const std::string s = legend_label(value);
    std::uint32_t codes = 0xffffffffu;
    for (std::size_t i = 0; i < s.size() && i < 8; ++i) {
        std::uint32_t c = 15;
        const char ch = s[i];
        if (ch >= '0' && ch <= '9') {
            c = std::uint32_t(ch - '0');
        } else if (ch == '.') {
            c = 10;
        } else if (ch == '-') {
            c = 11;
        } else if (ch == 'E') {
            c = 12;
        } else if (ch == '+') {
            c = 13;
        }
        codes &= ~(15u << (4 * i));
        codes |= c << (4 * i);
    }
    return codes;
}

void validate_composite_params(const CompositeParams& p) {
    const HatchingStyle& h = p.hatching;
    const ContourStyle& c = p.contour;
    require((p.styles & ~RAMUS_STYLE_ALL) == 0, "unknown style bits");
    require(positive(p.u_period) && positive(p.v_period), "uv periods must be positive");
    require(positive(p.u_max) && positive(p.v_max), "u/v colour map maxima must be positive");
    require(positive(p.u_spacing) && positive(p.v_spacing), "isoline spacings must be positive");
    require(positive(p.line_width), "line width must be positive");
    require(finite(p.glow_line_spacing) && p.glow_line_spacing >= 0.0f,
            "glow line spacing must be >= 0");
    require(positive(h.frequency), "hatching frequency must be positive");
    require(finite(h.width) && h.width >= 0.0f, "hatching width must be >= 0");
    require(positive(h.length) && positive(h.falloff), "hatching length and falloff must be > 0");
    require(h.layers >= 1 && h.layers <= 8, "hatching layers must be 1..8");
    require(finite(h.layer_offset) && finite(h.tilt), "hatching offsets must be finite");
    require(h.length_variation >= 0.0f && h.length_variation <= 1.0f && h.width_variation >= 0.0f &&
                h.width_variation <= 1.0f,
            "hatching variations must be in [0, 1]");
    require(h.ink >= 0.0f && h.ink <= 1.0f, "hatching ink must be in [0, 1]");
    require(positive(p.glow_radius), "glow radius must be positive");
    require(p.glow_strength >= 0.0f && p.glow_strength <= 1.0f, "glow strength must be in [0, 1]");
    require(positive(c.width), "contour width must be positive");
    require(finite(c.near_depth) && finite(c.far_depth) && c.far_depth > c.near_depth,
            "contour depth range must have far > near");
    require(positive(c.dash_spacing) && c.dash_duty > 0.0f && c.dash_duty <= 1.0f,
            "dash spacing must be positive and duty in (0, 1]");
    require(positive(c.dash_scalar_factor), "dash scalar factor must be positive");
    require(positive(c.arrow_spacing), "arrow spacing must be positive");
    require(positive(p.decal_u) && positive(p.decal_v), "decal cells must be positive");
    require(positive(p.texture_u) && positive(p.texture_v), "texture scale must be positive");
    require(p.texture_opacity >= 0.0f && p.texture_opacity <= 1.0f,
            "texture opacity must be in [0, 1]");
    require(positive(p.stipple_spacing) && positive(p.stipple_size),
            "stipple spacing and size must be positive");
    require(finite(p.scalar_min) && finite(p.scalar_max), "scalar range must be finite");
    require(p.ambient >= 0.0f && p.ambient <= 1.0f && p.specular >= 0.0f,
            "ambient must be in [0, 1], specular >= 0");
    require(finite(p.key_depth_ref) && p.key_depth_ref > 0.0f && p.key_exponent >= 0.0f,
            "JFA key encoding must have depth_ref > 0 and exponent >= 0");
}

CompositeKernels::CompositeKernels(engine::Context& context) : context_(&context) {
    sampler_ = engine::create_sampler(context, VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_REPEAT);
    engine::DescriptorLayoutBuilder lb;
    for (std::uint32_t i = 0; i < kCompositeInputImages; ++i) {
        lb.binding(i, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT);
    }
    lb.binding(kTextureBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
               VK_SHADER_STAGE_COMPUTE_BIT);
    lb.binding(kOutputBinding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT);
    lb.binding(kUniformBinding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT);
    layout_ = lb.build(context);
    for (std::uint32_t i = 0; i < kFramesInFlight; ++i) {
        pools_[i] = engine::DescriptorPool(context, 2,
                                           {{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 20},
                                            {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2},
                                            {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 2}});
        uniforms_[i] =
            engine::Buffer(context, sizeof(CompositeUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                           engine::MemoryUsage::Upload);
    }
    const std::uint8_t white[16] = {255, 255, 255, 255, 255, 255, 255, 255,
                                    255, 255, 255, 255, 255, 255, 255, 255};
    set_texture(2, 2, white);
}

void CompositeKernels::set_texture(std::uint32_t width, std::uint32_t height,
                                   std::span<const std::uint8_t> rgba) {
    require(width > 0 && height > 0, "texture size must be non-zero");
    require(rgba.size() == std::size_t(width) * height * 4,
            "texture bytes do not match width * height * 4");
    context_->wait_idle(); // the old texture may be in use by a pending frame
    engine::ImageCreateInfo info;
    info.format = VK_FORMAT_R8G8B8A8_UNORM;
    info.extent = {width, height};
    info.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    engine::Image image(*context_, info);
    engine::upload_image(*context_, image, std::as_bytes(rgba),
                         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    texture_ = std::move(image);
}

const engine::Pipeline& CompositeKernels::composite(const CompositeShape& shape) {
    auto it = pipelines_.find(shape);
    if (it == pipelines_.end()) {
        engine::Pipeline p = engine::ComputePipelineBuilder()
                                 .shader("composite.comp")
                                 .set_layout(layout_.get())
                                 .specialize({0, shape.styles})
                                 .specialize({1, shape.shading})
                                 .specialize({2, shape.colour_map})
                                 .specialize({3, shape.contour})
                                 .specialize({4, shape.v_from_image})
                                 .build(*context_);
        it = pipelines_.emplace(shape, std::move(p)).first;
    }
    return it->second;
}

void CompositeKernels::begin_frame() {
    frame_ = (frame_ + 1) % kFramesInFlight;
    pools_[frame_].reset();
}

VkDescriptorSet
CompositeKernels::composite_set(const std::array<VkImageView, kCompositeInputImages + 1>& views,
                                const void* uniforms, std::size_t bytes) {
    engine::Buffer& ub = uniforms_[frame_];
    std::memcpy(ub.mapped(), uniforms, bytes);
    const VkDescriptorSet set = pools_[frame_].allocate(layout_.get());
    engine::DescriptorWriter w;
    for (std::uint32_t i = 0; i < kCompositeInputImages; ++i) {
        w.storage_image(i, views[i]);
    }
    w.sampled_image(kTextureBinding, texture_.view(), sampler_.get());
    w.storage_image(kOutputBinding, views[kCompositeInputImages]);
    w.uniform_buffer(kUniformBinding, ub.handle());
    w.update(*context_, set);
    return set;
}

engine::ImageHandle add_composite_pass(engine::RenderGraph& graph, CompositeKernels& kernels,
                                       const CompositeParams& params,
                                       const CompositeInputs& inputs) {
    validate_composite_params(params);
    require(positive(params.tan_half_fov_x) && positive(params.tan_half_fov_y),
            "field-of-view tangents must be positive");
    require(finite(params.pixel_scale) && finite(params.pixel_offset) &&
                params.pixel_scale >= 0.0f && params.pixel_offset >= 0.0f &&
                params.pixel_scale + params.pixel_offset > 0.0f,
            "pixel scale must be non-negative and non-zero");
    ImageHandle out =
        graph.create_image("composite", engine::ImageDesc::frame_relative(kCompositeFormat));
    require(!params.v_from_image || inputs.v.valid(), "v_from_image needs a V image");
    const CompositeUniforms uniforms = pack(params);
    const CompositeShape shape = composite_shape(params);
    kernels.composite(shape); // compiled while the graph is declared, not while it records
    const bool on_background =
        (params.styles & kStyleGlow) != 0 || ((params.styles & kStyleScalar) != 0 && params.legend);
    const engine::PixelRegion region = on_background ? engine::PixelRegion{} : params.region;
    if (!region.whole_frame()) {
        // The shader's background pixel, display-encoded as it stores it.
        VkClearColorValue background{};
        for (int i = 0; i < 3; ++i) {
            background.float32[i] = std::sqrt(std::clamp(params.background[i], 0.0f, 1.0f));
        }
        background.float32[3] = std::clamp(params.background.a, 0.0f, 1.0f);
        out = graph.add_pass<ImageHandle>(
            "composite.clear", engine::PassKind::Transfer,
            [&](engine::PassBuilder& b, ImageHandle& d) { d = b.write(out, Access::TransferDst); },
            [background](engine::PassContext& ctx, const ImageHandle& d) {
                const VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
                vkCmdClearColorImage(ctx.command_buffer(), ctx.image(d), ctx.image_layout(d),
                                     &background, 1, &all);
            });
    }
    struct Data {
        std::array<ImageHandle, kCompositeInputImages> in;
        ImageHandle out;
    };
    const Data& data = graph.add_pass<Data>(
        "composite", engine::PassKind::Compute,
        [&](engine::PassBuilder& b, Data& d) {
            // The order of composite.comp's bindings 0..8; without a V image the depth stands in
            // for it (an R32F the shader does not read then).
            const std::array<ImageHandle, kCompositeInputImages> in = {
                inputs.normal,  inputs.depth,      inputs.u,
                inputs.v_depth, inputs.seeds,      inputs.keys,
                inputs.scalar,  inputs.contour_uv, params.v_from_image ? inputs.v : inputs.depth};
            for (std::size_t i = 0; i < in.size(); ++i) {
                d.in[i] = b.read(in[i], Access::StorageRead);
            }
            d.out = b.write(out, Access::StorageWrite);
        },
        [uniforms, shape, region, &kernels](engine::PassContext& ctx, const Data& d) {
            VkCommandBuffer cmd = ctx.command_buffer();
            const VkExtent2D extent = ctx.image_extent(d.out);
            const engine::PixelRegion r = region.in_frame(extent.width, extent.height);
            if (!r.inside(extent.width, extent.height)) {
                throw engine::Error("composite: region " + r.to_string() +
                                    " is not inside the frame");
            }
            CompositeUniforms u = uniforms;
            u.region[0] = r.x;
            u.region[1] = r.y;
            u.region[2] = std::int32_t(r.width);
            u.region[3] = std::int32_t(r.height);
            kernels.begin_frame();
            std::array<VkImageView, kCompositeInputImages + 1> views{};
            for (std::size_t i = 0; i < d.in.size(); ++i) {
                views[i] = ctx.image_view(d.in[i]);
            }
            views[kCompositeInputImages] = ctx.image_view(d.out);
            const VkDescriptorSet set = kernels.composite_set(views, &u, sizeof(u));
            const auto& p = kernels.composite(shape);
            p.bind(cmd);
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout(), 0, 1, &set, 0,
                                    nullptr);
            vkCmdDispatch(cmd, (r.width + 63) / 64, r.height, 1);
        });
    return data.out;
}

} // namespace ramus::passes
