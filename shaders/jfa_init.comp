#version 460
// JFA seed init (DESIGN.md frame step 3): contour pixels become seeds carrying their own
// coordinate; every pixel gets its key (see common/jfa_common.glsl). Reads the mask (sampled,
// a UNORM format holding 0 background, 0.5 surface, 1 contour as mask.png does) and the linear
// view depth; writes the first seed image and the key image over the region the JFA covers (the
// pass clears both seed images to "no seed" before).
#extension GL_GOOGLE_include_directive : require
#include "common/jfa_common.glsl"

layout(local_size_x = 64, local_size_y = 1) in;

layout(set = 0, binding = 0) uniform sampler2D mask_tex;
layout(set = 0, binding = 1) uniform sampler2D depth_tex;
layout(set = 0, binding = 2, r32ui) uniform writeonly uimage2D seed_out;
layout(set = 0, binding = 3, r32f) uniform writeonly image2D key_out;
// With surface_from_depth: the raster's linear depth (> 0 on the surface), and the mask holds the
// contour only (passes/jfa_pass.h JfaInputs::surface_depth).
layout(set = 0, binding = 4) uniform sampler2D surface_depth_tex;

layout(push_constant) uniform Push {
    ivec2 origin; // the region's, in the frame
    ivec2 size;   // the region's
    float inv_depth_ref;
    float two_a;
    uint surface_from_depth;
} pc;

void main() {
    const ivec2 rel = ivec2(gl_GlobalInvocationID.xy);
    if (rel.x >= pc.size.x || rel.y >= pc.size.y) {
        return;
    }
    const ivec2 p = pc.origin + rel;
    const float m = texelFetch(mask_tex, p, 0).r;
    const bool contour = m > 0.75;
    const float zs = pc.surface_from_depth != 0u ? texelFetch(surface_depth_tex, p, 0).r : 0.0;
    const float z = contour || pc.surface_from_depth == 0u ? texelFetch(depth_tex, p, 0).r : zs;
    const bool surface = !contour && (pc.surface_from_depth != 0u ? zs > 0.0 : m > 0.25);
    // Weights stay positive and finite: a seed needs a non-zero key.
    const float wz = clamp(jfa_weight(max(z, 1e-30), pc.inv_depth_ref, pc.two_a), 1e-37, 1e37);
    imageStore(seed_out, p, uvec4(contour ? jfa_pack(p) : JFA_NO_SEED));
    imageStore(key_out, p, vec4(contour ? -wz : (surface && z > 0.0 ? wz : 0.0)));
}
