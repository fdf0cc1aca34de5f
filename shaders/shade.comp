#version 460
// Shade pass (passes/shade_pass.*): headlight Blinn-Phong from the mask/depth G-buffer.
// The light sits at the eye; the per-pixel view vector is rebuilt from the pixel position and
// the linear view depth. Output gamma-2-encoded RGBA8; background pixels get the background colour.
#extension GL_GOOGLE_include_directive : require
#include "common/normal_encoding.glsl"

layout(local_size_x = 64, local_size_y = 1) in;

layout(set = 0, binding = 0, rg16_snorm) uniform readonly image2D normal_image;
layout(set = 0, binding = 1, r32f) uniform readonly image2D depth_image;
layout(set = 0, binding = 2, r32f) uniform readonly image2D attribute_image;
layout(set = 0, binding = 3, rgba8) uniform writeonly image2D out_image;

layout(push_constant) uniform ShadePush {
    vec4 base_colour;    // linear RGB, a unused
    vec4 background;     // linear RGB, alpha written for background pixels
    vec2 tan_half_fov;   // x, y
    vec2 attribute_range; // min, max (colour_by_attribute only)
    uint colour_by_attribute;
    float unused;
    float ambient;
    float specular;
} pc;

// Display encoding with gamma 2 (sqrt): close to sRGB, and far cheaper than pow() on lavapipe,
// where transcendentals dominated this pass.
vec3 encode_display(vec3 c) { return sqrt(clamp(c, 0.0, 1.0)); }

// A blue-white-red diverging ramp over t in [0, 1].
vec3 attribute_colour(float t) {
    const vec3 low = vec3(0.23, 0.30, 0.75);
    const vec3 mid = vec3(0.87, 0.87, 0.87);
    const vec3 high = vec3(0.71, 0.02, 0.15);
    t = clamp(t, 0.0, 1.0);
    return t < 0.5 ? mix(low, mid, 2.0 * t) : mix(mid, high, 2.0 * t - 1.0);
}

void main() {
    const ivec2 size = imageSize(out_image);
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= size.x || p.y >= size.y) {
        return;
    }
    if (!(imageLoad(depth_image, p).r > 0.0)) {
        imageStore(out_image, p, vec4(encode_display(pc.background.rgb), pc.background.a));
        return;
    }
    const float depth = imageLoad(depth_image, p).r;
    // Pixel centre in NDC (Vulkan: y down) -> view-space position at that depth.
    const vec2 ndc = (vec2(p) + 0.5) / vec2(size) * 2.0 - 1.0;
    // The view direction of the pixel's ray: independent of the depth (a position's squared
    // length would overflow float for meshes in units of 1e20).
    const vec3 v = normalize(vec3(-ndc.x * pc.tan_half_fov.x, ndc.y * pc.tan_half_fov.y, 1.0));
    vec3 n = normal_decode(imageLoad(normal_image, p).xy);
    if (dot(n, v) < 0.0) {
        n = -n; // interpolated normals at silhouettes may face slightly away
    }
    vec3 albedo = pc.base_colour.rgb;
    if (pc.colour_by_attribute != 0u) {
        const float a = imageLoad(attribute_image, p).r;
        const float span = max(pc.attribute_range.y - pc.attribute_range.x, 1e-20);
        albedo = attribute_colour((a - pc.attribute_range.x) / span);
    }
    // Headlight: light direction = view direction, so the half vector is v as well.
    const float diffuse = max(dot(n, v), 0.0);
    // Specular exponent 32 by repeated squaring (no pow()).
    float spec = diffuse * diffuse;
    spec *= spec;
    spec *= spec;
    spec *= spec;
    spec *= spec;
    const vec3 colour = albedo * (pc.ambient + (1.0 - pc.ambient) * diffuse) + pc.specular * spec;
    imageStore(out_image, p, vec4(encode_display(colour), 1.0));
}
