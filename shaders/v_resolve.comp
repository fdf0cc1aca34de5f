#version 460
// V resolve (DESIGN.md frame step 5, paper Eq. 4): V = distance to the chosen seed (pixels) x d_p,
// with d_p the world-space size of one pixel at the seed's (the contour's) linear depth z:
// d_p = pixel_scale.x * z + pixel_scale.y (perspective: 2 tan(fovy/2) / height * z; orthographic:
// view height / height). Measuring d_p at the contour rather than at the pixel makes V of a tube's
// centre equal its radius (the contour lies at the tube's axis depth, the front surface nearer).
// Contour pixels get V = 0; pixels without an eligible seed get +inf.
#extension GL_GOOGLE_include_directive : require
#include "common/jfa_common.glsl"

layout(local_size_x = 64, local_size_y = 1) in;

layout(set = 0, binding = 0, r32ui) uniform readonly uimage2D seed_in;
layout(set = 0, binding = 1, r32f) uniform readonly image2D key_img;
layout(set = 0, binding = 2, r32f) uniform writeonly image2D v_out;

layout(push_constant) uniform Push {
    ivec2 size;
    vec2 pixel_scale;
    float depth_ref; // the JFA's key encoding (common/jfa_common.glsl)
    float two_a;
} pc;

void main() {
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= pc.size.x || p.y >= pc.size.y) {
        return;
    }
    const uint s = imageLoad(seed_in, p).x;
    const float key = s == JFA_NO_SEED ? 0.0 : imageLoad(key_img, min(jfa_unpack(s), pc.size - 1)).x;
    imageStore(v_out, p, vec4(jfa_v(p, s, key, pc.pixel_scale, pc.depth_ref, pc.two_a)));
}
