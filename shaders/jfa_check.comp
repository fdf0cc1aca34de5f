#version 460
// Verifies a capped JFA (passes/jfa_pass.*): steps K ... 1 reach every seed within 2K - 1 pixels
// of a pixel. The distance to the nearest seed changes by at most one pixel from pixel to pixel,
// so surface pixels whose seeds lie beyond that reach border pixels whose seeds lie within two
// pixels of it; such a pixel (distance >= limit) sets the flag that arms the full steps. A pixel
// with no seed at all does not: the full JFA leaves those without one too (e.g. the inside of an
// open vessel, whose rim is no contour). Under the depth filter the bound is a heuristic.
#extension GL_GOOGLE_include_directive : require
#include "common/jfa_common.glsl"

layout(local_size_x = 64, local_size_y = 1) in;

layout(set = 0, binding = 0, r32ui) uniform readonly uimage2D seed_img;
layout(set = 0, binding = 1, r32f) uniform readonly image2D key_img;
layout(std430, set = 0, binding = 2) buffer Fallback { uint needed; } fallback;

layout(push_constant) uniform Push {
    ivec2 origin;  // region origin in the frame (pixels)
    ivec2 size;    // region size
    float limit2;  // squared distance (pixels) at and beyond which the cap may have cut seeds off
} pc;

void main() {
    const ivec2 rel = ivec2(gl_GlobalInvocationID.xy);
    if (rel.x >= pc.size.x || rel.y >= pc.size.y) {
        return;
    }
    const ivec2 p = pc.origin + rel;
    const uint s = imageLoad(seed_img, p).x;
    const vec2 d = vec2(jfa_unpack(s) - p);
    // Surface pixels only: contour pixels are their own seeds, background ones are not read in
    // the modes that cap the JFA.
    if (imageLoad(key_img, p).x > 0.0 && s != JFA_NO_SEED && dot(d, d) >= pc.limit2) {
        fallback.needed = 1u;
    }
}
