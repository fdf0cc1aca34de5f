#version 460
// Illustrative compositing (passes/composite_pass.*; DESIGN.md frame step 6; paper 4.2-4.4):
// every style of a render in one pass over the frame, from the G-buffer (normal, depth, U), the
// depth-aware JFA seeds (V from the seed and its depth, as v_resolve.comp), the scalar and the
// contour margin's (U, V).
// Order on the surface: albedo (base | U | V | UV | scalar map | texture) -> headlight
// Blinn-Phong (unless off or the scalar map, which stays unshaded) -> stipple -> decals ->
// isolines -> hatching -> contour margin. Background: colour -> glow -> isolines of the glow
// metric. Output: display-encoded (gamma 2) RGBA8, as the shade pass.
#extension GL_GOOGLE_include_directive : require
#include "common/jfa_common.glsl"
#include "common/normal_encoding.glsl"
#include "common/style_bits.h"
#include "common/style_chroma_depth.glsl"
#include "common/style_colour_maps.glsl"
#include "common/style_dashes.glsl"
#include "common/style_font.glsl"
#include "common/style_decals.glsl"
#include "common/style_glow.glsl"
#include "common/style_hatching.glsl"
#include "common/style_isolines.glsl"
#include "common/style_stipple.glsl"
#include "common/style_texture.glsl"

layout(local_size_x = 64, local_size_y = 1) in;

layout(set = 0, binding = 0, rg16_snorm) uniform readonly image2D normal_image;
layout(set = 0, binding = 1, r32f) uniform readonly image2D depth_image;
layout(set = 0, binding = 2, r32f) uniform readonly image2D u_image;
layout(set = 0, binding = 3, r32f) uniform readonly image2D v_depth_image;
layout(set = 0, binding = 4, r32ui) uniform readonly uimage2D seed_image;
layout(set = 0, binding = 5, r32f) uniform readonly image2D key_image;
layout(set = 0, binding = 6, r32f) uniform readonly image2D scalar_image;
layout(set = 0, binding = 7, rg32f) uniform readonly image2D contour_uv_image;
layout(set = 0, binding = 8, r32f) uniform readonly image2D v_image; // with kVFromImage
layout(set = 0, binding = 9) uniform sampler2D texture_image;
layout(set = 0, binding = 10, rgba8) uniform writeonly image2D out_image;
// The style shape (passes::CompositeShape) as specialization constants: the compiler drops the
// code of every style a pipeline does not draw. lavapipe runs a skipped branch masked at its full
// cost, so a style that uniform flags switched off would still cost its price per pixel.
layout(constant_id = 0) const uint kStyles = 0u;       // common/style_bits.h RAMUS_STYLE_*
layout(constant_id = 1) const uint kShading = 1u;      // 0: unshaded albedo
layout(constant_id = 2) const uint kColourMap = 0u;    // RAMUS_COLOUR_MAP_*
layout(constant_id = 3) const uint kContourFlags = 0u; // RAMUS_CONTOUR_*
layout(constant_id = 4) const uint kVFromImage = 0u;    // 1: V from v_image (the coherent V)

layout(set = 0, binding = 11, std140) uniform Params {
    vec4 base_colour;   // rgb linear, a ambient
    vec4 background;    // rgb linear, a alpha
    vec4 camera;        // tan_half_fov x y, pixel scale (d_p = z * z_ + w)
    vec4 jfa;           // key depth_ref, key 2a, glow radius px, glow strength
    vec4 glow_colour;   // rgb linear, a specular
    vec4 uv_map;        // u period, v period, u max, v max
    vec4 isolines;      // u spacing, v spacing, width px, glow metric spacing px
    vec4 hatch0;        // f, w, l, s
    vec4 hatch1;        // layers, layer offset, tilt, seed
    vec4 hatch2;        // length variation, width variation, scalar drive, ink
    vec4 contour0;      // width (px or world), near depth, far depth, dash spacing
    vec4 contour1;      // dash duty, dash scalar factor, arrow spacing, arrow length (in widths)
    vec4 contour_colour;
    vec4 decal;         // spacing u, spacing v, unused, unused
    vec4 decal_colour;
    vec4 tex;           // world per repeat u, v, opacity, unused
    vec4 stipple;       // spacing, dot size, unused, unused
    vec4 scalar;        // min, max, legend, unused
    vec4 ink;           // rgb linear ink colour of lines and strokes
    uvec4 legend_text;  // max, mid, min labels (common/style_font.glsl codes)
    ivec4 region;       // x, y, width, height: the pixels this dispatch covers
} P;

ivec2 g_size;

bool on(uint s) { return (kStyles & s) != 0u; }
bool contour_on(uint c) { return (kContourFlags & c) != 0u; }
vec3 encode_display(vec3 c) { return sqrt(clamp(c, 0.0, 1.0)); }
float luminance(vec3 c) { return dot(c, vec3(0.2126, 0.7152, 0.0722)); }
float pixel_size(float z) { return P.camera.z * z + P.camera.w; }

bool is_surface(ivec2 q) { return imageLoad(depth_image, q).r > 0.0; }

/// |grad U| per pixel from finite differences over surface neighbours.
float u_change_per_pixel(ivec2 p, float u) {
    float gx = 0.0, gy = 0.0;
    int nx = 0, ny = 0;
    const ivec2 dirs[4] = ivec2[4](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1));
    for (int i = 0; i < 4; ++i) {
        const ivec2 q = clamp(p + dirs[i], ivec2(0), g_size - 1);
        if (q != p && is_surface(q)) {
            const float d = abs(imageLoad(u_image, q).r - u);
            if (i < 2) {
                gx = max(gx, d);
                ++nx;
            } else {
                gy = max(gy, d);
                ++ny;
            }
        }
    }
    // Scaled before squaring: U changes by ~1e19 per pixel on a mesh in units of 1e20.
    const float m = max(gx, gy);
    return m > 0.0 ? m * length(vec2(gx, gy) / m) : 0.0;
}

float scalar_t(float s) {
    const float span = P.scalar.y - P.scalar.x;
    return span > 0.0 ? clamp((s - P.scalar.x) / span, 0.0, 1.0) : 0.5;
}

HatchingParams hatching_params() {
    HatchingParams h;
    h.f = P.hatch0.x;
    h.w = P.hatch0.y;
    h.l = P.hatch0.z;
    h.s = P.hatch0.w;
    h.layers = int(P.hatch1.x);
    h.layer_offset = P.hatch1.y;
    h.tilt = P.hatch1.z;
    h.seed = uint(P.hatch1.w);
    h.length_variation = P.hatch2.x;
    h.width_variation = P.hatch2.y;
    return h;
}

/// The contour margin's colour at depth z (chroma-depth or the fixed colour).
vec3 margin_colour(float z) {
    if (contour_on(RAMUS_CONTOUR_CHROMA)) {
        return style_chroma_depth((z - P.contour0.y) / max(P.contour0.z - P.contour0.y, 1e-20));
    }
    return P.contour_colour.rgb;
}

/// Whether a margin pixel at (u, across in [0, 1] from the silhouette inwards) is drawn, and its
/// colour (dashes and arrows).
bool margin_shade(float u, float across, float z, float s_t, float px_u, float px_across,
                  inout vec3 colour) {
    if (contour_on(RAMUS_CONTOUR_DASHES)) {
        float spacing = P.contour0.w;
        if (contour_on(RAMUS_CONTOUR_DASH_SCALAR)) {
            spacing *= mix(1.0, P.contour1.y, s_t);
        }
        if (!style_dash_on(u, spacing, P.contour1.x)) {
            return false;
        }
    }
    colour = margin_colour(z);
    if (contour_on(RAMUS_CONTOUR_ARROWS)) {
        const float spacing = P.contour1.z;
        const float a = fract(u / spacing);
        const float c = 2.0 * clamp(across, 0.0, 1.0) - 1.0;
        const float cover = style_arrow(a, c, px_u / spacing, 2.0 * px_across);
        colour = mix(colour, vec3(1.0) - colour * 0.85, cover);
    }
    return true;
}

vec3 legend(ivec2 p, bool inside_bar, out bool hit) {
    hit = false;
    const int x1 = g_size.x - max(g_size.x / 40, 12), x0 = x1 - max(g_size.x / 60, 8);
    const int y0 = g_size.y / 5, y1 = g_size.y - g_size.y / 5;
    if (p.x < x0 - 1 || p.x > x1 || p.y < y0 - 1 || p.y > y1) {
        return vec3(0.0);
    }
    hit = true;
    if (p.x == x0 - 1 || p.x == x1 || p.y == y0 - 1 || p.y == y1) {
        return vec3(0.0);
    }
    const float t = 1.0 - (float(p.y - y0) + 0.5) / float(y1 - y0);
    return style_to_linear(style_colour_map(kColourMap, t));
}

/// The legend's max / mid / min labels, right-aligned left of the bar at its top, middle and
/// bottom, in the ink colour (font pixels of max(1, height / 240) screen pixels).
bool legend_label_hit(ivec2 p) {
    const int x1 = g_size.x - max(g_size.x / 40, 12), x0 = x1 - max(g_size.x / 60, 8);
    const int y0 = g_size.y / 5, y1 = g_size.y - g_size.y / 5;
    const int scale = max(1, g_size.y / 240);
    const int right = x0 - 3 * scale;
    if (p.x >= right || p.x < right - 32 * scale || p.y < y0 - 4 * scale ||
        p.y > y1 + 4 * scale) {
        return false;
    }
    const int ys[3] = int[3](y0, (y0 + y1) / 2, y1 - 1);
    for (int i = 0; i < 3; ++i) {
        const uint text = P.legend_text[i];
        const int width = style_text_length(text) * 4 * scale - scale;
        const ivec2 origin = ivec2(right - width, ys[i] - (5 * scale) / 2);
        if (style_text(text, p, origin, scale)) {
            return true;
        }
    }
    return false;
}

void main() {
    g_size = imageSize(out_image);
    const ivec2 rel = ivec2(gl_GlobalInvocationID.xy);
    if (rel.x >= P.region.z || rel.y >= P.region.w) {
        return;
    }
    const ivec2 p = P.region.xy + rel;
    if (on(RAMUS_STYLE_SCALAR) && P.scalar.z > 0.5) {
        bool hit;
        const vec3 l = legend(p, true, hit);
        if (hit) {
            imageStore(out_image, p, vec4(encode_display(l), 1.0));
            return;
        }
        if (legend_label_hit(p)) {
            imageStore(out_image, p, vec4(encode_display(P.ink.rgb), 1.0));
            return;
        }
    }
    const vec2 cuv = imageLoad(contour_uv_image, p).rg;
    const bool surface = is_surface(p);
    const bool contour_pixel = !surface && cuv.y >= 0.0;
    const uint seed = imageLoad(seed_image, p).x;
    const bool has_seed = seed != JFA_NO_SEED;
    const ivec2 q = jfa_unpack(seed);
    const float d_c = has_seed ? length(vec2(q - p)) : JFA_INF;
    const float z_seed =
        has_seed ? jfa_depth_of_weight(-imageLoad(key_image, min(q, g_size - 1)).x, P.jfa.x, P.jfa.y)
                 : 0.0;

    if (surface) {
        const float z = imageLoad(depth_image, p).r;
        const float u = imageLoad(u_image, p).r;
        const float s_t = scalar_t(imageLoad(scalar_image, p).r);
        const float dp = pixel_size(has_seed ? z_seed : z);
        // V (paper Eq. 4) as v_resolve.comp computes it, from the same seed and key, or the
        // coherent V carried between frames (v_coherent.comp).
        const float v = kVFromImage != 0u ? imageLoad(v_image, p).r : (has_seed ? d_c * dp : 0.0);
        bool unshaded = kShading == 0u;
        vec3 albedo = P.base_colour.rgb;
        if (on(RAMUS_STYLE_U)) {
            albedo = style_to_linear(style_colour_map(kColourMap, u / P.uv_map.z));
        }
        if (on(RAMUS_STYLE_V)) {
            albedo = style_to_linear(style_colour_map(kColourMap, v / P.uv_map.w));
        }
        if (on(RAMUS_STYLE_UV)) {
            albedo = style_to_linear(vec3(fract(u / P.uv_map.x), fract(v / P.uv_map.y), 0.35));
        }
        if (on(RAMUS_STYLE_SCALAR)) {
            albedo = style_to_linear(style_colour_map(kColourMap, s_t));
            unshaded = true;
        }
        if (on(RAMUS_STYLE_BRANCHES)) {
            // The scalar holds the vertex's branch id, rastered flat (no blend between ids).
            albedo = style_to_linear(style_branch_colour(imageLoad(scalar_image, p).r));
        }
        if (on(RAMUS_STYLE_TEXTURE)) {
            const vec4 t = texture(texture_image, style_texture_coord(u, v, P.tex.xy));
            albedo = mix(albedo, style_to_linear(t.rgb), t.a * P.tex.z);
        }
        vec3 colour = albedo;
        if (!unshaded) {
            const vec2 ndc = (vec2(p) + 0.5) / vec2(g_size) * 2.0 - 1.0;
            // The pixel ray's direction (no depth: a squared world length overflows at 1e20).
            const vec3 view = normalize(vec3(-ndc.x * P.camera.x, ndc.y * P.camera.y, 1.0));
            vec3 n = normal_decode(imageLoad(normal_image, p).xy);
            if (dot(n, view) < 0.0) {
                n = -n;
            }
            const float diffuse = max(dot(n, view), 0.0);
            float spec = diffuse * diffuse;
            spec *= spec;
            spec *= spec;
            spec *= spec;
            spec *= spec; // exponent 32, the shade pass's
            colour = albedo * (P.base_colour.a + (1.0 - P.base_colour.a) * diffuse) +
                     P.glow_colour.a * spec;
        }
        if (on(RAMUS_STYLE_STIPPLE)) {
            const float dark = 1.0 - luminance(colour);
            const float cover =
                style_stipple(vec2(u, v), P.stipple.x, dark, P.stipple.y, P.stipple.x / dp);
            colour = mix(vec3(1.0), P.ink.rgb, cover);
        }
        if (on(RAMUS_STYLE_DECALS)) {
            const float a = fract(u / P.decal.x);
            const float c = 2.0 * fract(v / P.decal.y) - 1.0;
            const float cover = style_arrow(a, c, dp / P.decal.x, 2.0 * dp / P.decal.y);
            colour = mix(colour, P.decal_colour.rgb, cover);
        }
        if (on(RAMUS_STYLE_ISOLINES)) {
            const float lu = style_isoline(u, P.isolines.x, u_change_per_pixel(p, u), P.isolines.z);
            const float lv = has_seed ? style_isoline(v, P.isolines.y, dp, P.isolines.z) : 0.0;
            colour = mix(colour, P.ink.rgb, max(lu, lv));
        }
        if (on(RAMUS_STYLE_HATCHING)) {
            const float variation = P.hatch2.z > 0.5 ? s_t : 1.0;
            const float h = style_hatching(hatching_params(), u, has_seed ? v : 1e30, variation);
            // h is the paper's pixel intensity (Eq. 7-9): it scales the displayed colour. Mixed
            // in linear light a stroke of h = 0.5 would show only 29% darker (gamma 2).
            const float keep = mix(1.0, h, P.hatch2.w);
            colour = style_to_linear(mix(encode_display(P.ink.rgb), encode_display(colour), keep));
        }
        if (on(RAMUS_STYLE_CONTOUR) && has_seed) {
            const bool world = contour_on(RAMUS_CONTOUR_WORLD);
            const float dist = world ? v : d_c; // from the silhouette, world units or pixels
            const float width = P.contour0.x;
            if (dist < width + (world ? 0.0 : 0.5)) {
                vec3 m = colour;
                const float px_across = world ? dp / width : 1.0 / width;
                if (margin_shade(u, dist / width, z, s_t, dp, px_across, m)) {
                    colour = m;
                }
            }
        }
        imageStore(out_image, p, vec4(encode_display(colour), 1.0));
        return;
    }

    vec3 colour = P.background.rgb;
    float alpha = P.background.a;
    if (contour_pixel && on(RAMUS_STYLE_CONTOUR)) {
        // The contour geometry outside the silhouette: part of the margin (its own U, V in
        // [0, extrusion]); its depth is the silhouette's.
        const float z = imageLoad(v_depth_image, p).r;
        // The scalar of the nearest surface pixel (the quads carry no scalar).
        float s = 0.0;
        bool found = false;
        for (int dy = -2; dy <= 2 && !found; ++dy) {
            for (int dx = -2; dx <= 2 && !found; ++dx) {
                const ivec2 r = clamp(p + ivec2(dx, dy), ivec2(0), g_size - 1);
                if (is_surface(r)) {
                    s = imageLoad(scalar_image, r).r;
                    found = true;
                }
            }
        }
        vec3 m = colour;
        const float dp = pixel_size(z);
        if (margin_shade(cuv.x, 0.0, z, found ? scalar_t(s) : 0.5, dp, 1.0, m)) {
            imageStore(out_image, p, vec4(encode_display(m), 1.0));
            return;
        }
    }
    if (on(RAMUS_STYLE_GLOW) && has_seed) {
        const float metric = style_glow_metric(d_c, z_seed, P.jfa.x, 0.5 * P.jfa.y);
        const float g = style_glow(metric, P.jfa.z) * P.jfa.w;
        colour = mix(colour, P.glow_colour.rgb, g);
        alpha = max(alpha, g);
        if (on(RAMUS_STYLE_ISOLINES) && P.isolines.w > 0.0) {
            const float line = style_isoline(metric, P.isolines.w, pow(z_seed / P.jfa.x, 0.5 * P.jfa.y),
                                             P.isolines.z) * 0.6;
            colour = mix(colour, P.ink.rgb, line);
            alpha = max(alpha, line);
        }
    }
    imageStore(out_image, p, vec4(encode_display(colour), alpha));
}
