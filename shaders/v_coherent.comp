#version 460
// The coherent V (passes/v_coherent_pass.h): each surface pixel's world point is carried into the
// previous frame (its camera), where the previous frame's V on the same surface (four texels
// whose stored depth matches the point's depth there, bilinear) is the history; V moves from it
// towards this frame's V (from the JFA seed, as v_resolve.comp) by `blend`; without history
// (disocclusions, the first frame after a cut or a still camera) it is this frame's V. Writes the
// V the composite reads and this frame's (V, depth) as the next history.

#extension GL_GOOGLE_include_directive : require
#include "common/jfa_common.glsl"

layout(local_size_x = 64, local_size_y = 1) in;

layout(set = 0, binding = 0, r32ui) uniform readonly uimage2D seed_image; // jfa_pass
layout(set = 0, binding = 1, r32f) uniform readonly image2D depth_img; // linear depth, 0 = none
layout(set = 0, binding = 2, rg32f) uniform readonly image2D history_in;
layout(set = 0, binding = 3, r32f) uniform writeonly image2D v_out;
layout(set = 0, binding = 4, rg32f) uniform writeonly image2D history_out;
layout(set = 0, binding = 5, r32f) uniform readonly image2D key_image; // jfa_pass

layout(push_constant) uniform Push {
    mat4 to_previous_clip; // this frame's view space -> the previous frame's clip space
    vec4 ray;              // x, y: view-space ray slope per NDC unit; z: blend; w: tolerance
    vec4 v_scale;          // this frame's V (v_resolve.comp): pixel scale x, y; depth_ref; 2a
    ivec2 size;
    uint history_valid;
} pc;

void main() {
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= pc.size.x || p.y >= pc.size.y) {
        return;
    }
    const uint seed = imageLoad(seed_image, p).x;
    const float key =
        seed == JFA_NO_SEED ? 0.0 : imageLoad(key_image, min(jfa_unpack(seed), pc.size - 1)).x;
    const float vf = jfa_v(p, seed, key, pc.v_scale.xy, pc.v_scale.z, pc.v_scale.w);
    const float z = imageLoad(depth_img, p).r;
    float v = vf;
    if (z > 0.0 && pc.history_valid != 0u && !isinf(vf)) {
        const vec2 ndc = (vec2(p) + 0.5) / vec2(pc.size) * 2.0 - 1.0;
        const vec4 c = pc.to_previous_clip * vec4(vec3(ndc * pc.ray.xy, -1.0) * z, 1.0);
        if (c.w > 0.0) {
            // Perspective: clip w is the previous frame's linear view depth of the point.
            const vec2 q = (c.xy / c.w * 0.5 + 0.5) * vec2(pc.size) - 0.5;
            const ivec2 q0 = ivec2(floor(q));
            const vec2 t = q - vec2(q0);
            float sum = 0.0, weight = 0.0;
            if (all(greaterThanEqual(q0, ivec2(0))) && all(lessThan(q0 + 1, pc.size))) {
                for (int k = 0; k < 4; ++k) {
                    const ivec2 o = ivec2(k & 1, k >> 1);
                    const vec2 h = imageLoad(history_in, q0 + o).rg;
                    const float w = (o.x == 1 ? t.x : 1.0 - t.x) * (o.y == 1 ? t.y : 1.0 - t.y);
                    if (h.g > 0.0 && abs(h.g - c.w) <= pc.ray.w && !isinf(h.r)) {
                        sum += w * h.r;
                        weight += w;
                    }
                }
            }
            if (weight > 0.5) {
                v = mix(sum / weight, vf, pc.ray.z);
            }
        }
    }
    imageStore(v_out, p, vec4(v));
    imageStore(history_out, p, vec4(v, z > 0.0 ? z : 0.0, 0.0, 0.0));
}
