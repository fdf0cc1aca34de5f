// Shared definitions of the depth-aware JFA (paper Section 3 "Screen-space: V", Section 4.2).
//
// Seed image (R32_UINT): a seed's pixel coordinate packed as x | y << 16, JFA_NO_SEED when the
// pixel holds no seed yet (LAVAPIPE.md: one 32-bit word per tap is the cheapest encoding).
// Key image (R32_SFLOAT), written once by jfa_init.comp, one word that the steps need per pixel
// and per seed, in "weight space" w(z) = (z / depth_ref)^(2a) (w(z) = z when a = 0). w is
// strictly increasing in z, so comparing weights is comparing depths, and a seed's weight is the
// factor the background metric d_c^2 * w needs (no pow per tap in the steps):
//   background: 0             (ranks seeds by d_c^2 * w_seed, i.e. d_c * d^a, paper 4.2)
//   surface:    +w(depth)     (accepts only seeds with w > own w: farther seeds, paper Fig. 6)
//   contour:    -w(depth)     (a seed)
#ifndef RAMUS_JFA_COMMON_GLSL
#define RAMUS_JFA_COMMON_GLSL

const uint JFA_NO_SEED = 0xffffffffu;
#define JFA_INF uintBitsToFloat(0x7f800000u)

uint jfa_pack(ivec2 p) { return uint(p.x) | (uint(p.y) << 16); }
ivec2 jfa_unpack(uint s) { return ivec2(int(s & 0xffffu), int(s >> 16)); }

/// w(z) for z > 0; a2 = 2a.
float jfa_weight(float z, float inv_depth_ref, float a2) {
    return a2 > 0.0 ? pow(z * inv_depth_ref, a2) : z;
}
/// The depth z with w(z) = w.
float jfa_depth_of_weight(float w, float depth_ref, float a2) {
    return a2 > 0.0 ? depth_ref * pow(w, 1.0 / a2) : w;
}

/// V (paper Eq. 4) at pixel p from its chosen seed: the pixel distance to the seed times d_p, the
/// world size of a pixel at the seed's (the contour's) linear depth, d_p = pixel_scale.x * z +
/// pixel_scale.y; 0 on a seed, +inf without one. `seed_key` is the key image at the seed.
float jfa_v(ivec2 p, uint seed, float seed_key, vec2 pixel_scale, float depth_ref, float a2) {
    if (seed == JFA_NO_SEED) {
        return JFA_INF;
    }
    const float z = jfa_depth_of_weight(-seed_key, depth_ref, a2);
    return length(vec2(jfa_unpack(seed) - p)) * (pixel_scale.x * z + pixel_scale.y);
}

#endif
