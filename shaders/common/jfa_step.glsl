// One JFA step of step size k (DESIGN.md frame step 4) with the depth filter (paper Fig. 6) and
// the depth-aware background metric d_c * d^a (paper 4.2), register-blocked: each invocation
// owns BX x BY pixels spaced k apart, (x0 + a*k, y0 + b*k), whose 3x3 tap neighbourhoods overlap
// in a (BX+2) x (BY+2) tap grid. Every tap's seed word and that seed's depth are loaded once and
// shared, so a 2x2 block loads 16 seeds + 16 seed depths instead of 4 * (9 + 9): on lavapipe the
// cost follows the 32-bit values fetched per pixel (LAVAPIPE.md).
//
// Includers define BX and BY (1 or 2) before including, and RAMUS_JFA_CHECK_CAP for the last
// step of a verified cap (passes/jfa_pass.h JfaParams::verify_cap): the steps K ... 1 reach
// every seed within 2K - 1 pixels, and the distance to the nearest seed changes by at most one
// pixel from pixel to pixel, so surface pixels whose seeds lie beyond that reach border pixels
// whose seeds lie within two pixels of it. Such a pixel (d^2 >= limit2) sets the flag that arms
// the full steps. A pixel without any seed does not: the full JFA leaves those without one too
// (e.g. the inside of an open vessel, whose rim is no contour). Under the depth filter the bound
// is a heuristic. Taps are clamped to the region
// (branchless); the region is the part of the frame the JFA covers (all of it in full mode).
// Ranking: surface pixels minimise d^2 among seeds with depth > own depth; contour pixels keep
// themselves (distance 0); background pixels minimise d^2 * w_seed = d^2 (d_seed / d_ref)^(2a).
#include "common/jfa_common.glsl"

layout(local_size_x = 64, local_size_y = 1) in;

layout(set = 0, binding = 0, r32ui) uniform readonly uimage2D seed_in;
layout(set = 0, binding = 1, r32ui) uniform writeonly uimage2D seed_out;
layout(set = 0, binding = 2, r32f) uniform readonly image2D key_img;
#ifdef RAMUS_JFA_CHECK_CAP
layout(std430, set = 0, binding = 3) buffer Fallback { uint needed; } fallback;
#endif

layout(push_constant) uniform Push {
    ivec2 origin;        // region origin in the frame (pixels)
    ivec2 size;          // region size
    ivec2 frame_max;     // frame size - 1 (clamps seed-depth fetches)
    int step;            // k, a power of two
    int log2_step;       // log2(k): shifts instead of integer division (no SIMD divide on CPUs)
    float background_a;  // 1: background ranks by d^2 * w_seed; 0 (a = 0): by d^2 alone
    float limit2;        // RAMUS_JFA_CHECK_CAP: squared seed distance that arms the full steps
} pc;

int block_base(int i, int k, int b) {
    return b == 1 ? i : ((i >> pc.log2_step) << (pc.log2_step + 1)) + (i & (k - 1));
}

void main() {
    const int k = pc.step;
    const int x0 = block_base(int(gl_GlobalInvocationID.x), k, BX);
    const int y0 = block_base(int(gl_GlobalInvocationID.y), k, BY);
    if (x0 >= pc.size.x || y0 >= pc.size.y) {
        return;
    }
    const ivec2 lo = pc.origin;
    const ivec2 hi = pc.origin + pc.size - 1;
    const ivec2 base = pc.origin + ivec2(x0, y0);

    uint tap_seed[BY + 2][BX + 2];
    vec2 tap_pos[BY + 2][BX + 2];
    float tap_w[BY + 2][BX + 2];    // seed weight w(depth), -inf for no seed
    float tap_bg_w[BY + 2][BX + 2]; // background factor, +inf for no seed
    for (int ty = 0; ty < BY + 2; ++ty) {
        const int cy = clamp(base.y + (ty - 1) * k, lo.y, hi.y);
        for (int tx = 0; tx < BX + 2; ++tx) {
            const int cx = clamp(base.x + (tx - 1) * k, lo.x, hi.x);
            const uint s = imageLoad(seed_in, ivec2(cx, cy)).x;
            const ivec2 q = jfa_unpack(s);
            const float key = imageLoad(key_img, min(q, pc.frame_max)).x;
            const bool valid = s != JFA_NO_SEED;
            const float w = valid ? -key : -JFA_INF;
            tap_seed[ty][tx] = s;
            tap_pos[ty][tx] = vec2(q);
            tap_w[ty][tx] = w;
            tap_bg_w[ty][tx] = valid ? (pc.background_a > 0.0 ? w : 1.0) : JFA_INF;
        }
    }
    for (int b = 0; b < BY; ++b) {
        for (int a = 0; a < BX; ++a) {
            const ivec2 rel = ivec2(x0 + a * k, y0 + b * k);
            if (rel.x >= pc.size.x || rel.y >= pc.size.y) {
                continue;
            }
            const ivec2 p = pc.origin + rel;
            const float own = imageLoad(key_img, p).x;
            const bool bg = own == 0.0;
            const float threshold = own > 0.0 ? own : -JFA_INF;
            const vec2 pf = vec2(p);
            float best = JFA_INF;
            uint best_seed = JFA_NO_SEED;
            for (int dy = 0; dy < 3; ++dy) {
                for (int dx = 0; dx < 3; ++dx) {
                    const vec2 d = tap_pos[b + dy][a + dx] - pf;
                    const float surf_w = tap_w[b + dy][a + dx] > threshold ? 1.0 : JFA_INF;
                    const float m = dot(d, d) * (bg ? tap_bg_w[b + dy][a + dx] : surf_w);
                    const bool better = m < best;
                    best = better ? m : best;
                    best_seed = better ? tap_seed[b + dy][a + dx] : best_seed;
                }
            }
            imageStore(seed_out, p, uvec4(best_seed));
#ifdef RAMUS_JFA_CHECK_CAP
            // A surface pixel's best is its d^2 (weight 1) once it has a seed.
            if (own > 0.0 && best_seed != JFA_NO_SEED && best >= pc.limit2) {
                fallback.needed = 1u;
            }
#endif
        }
    }
}
