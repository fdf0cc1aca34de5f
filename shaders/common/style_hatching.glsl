// Hatching strokes from (U, V): paper Section 4.3, Eq. (5)-(9).
//   b = floor((U + o) f)                 (5)  bin index
//   u^ = (U + o) f - b                   (6)  position inside the bin, [0, 1)
//   h = cos(2 pi u^) 0.5 + 0.5 + w       (7)  dark (h = w) at the bin centre: a stroke along the
//                                             isoline of U; larger w gives thinner strokes
//   t = clamp(V / l, 0, 1)^s             (8)  stroke length l measured from the contour (V = 0)
//   h <- (1 - t) h + t                   (9)  the stroke fades out with falloff s
// Variation (paper 4.3): r1, r2 from a hash of b and a per-layer seed; length l (1 + a_l (2 r1 - 1))
// (the paper's l a (2 r1 - 1) gives negative lengths for half of the bins; this keeps the mean at
// l), width w mixed towards r2 by a_w. Layers: offset o = o_k + tilt V (tilted strokes, Fig. 11
// right), o_k = k * layer_offset / f; the layers' intensities multiply. scalar_t in [0, 1] scales
// both variations (Fig. 12: uniform strokes at 0, fully varied at 1). h is a pixel intensity: the
// composite scales the displayed (gamma-encoded) colour by it, as the paper's renderer does.
#ifndef RAMUS_STYLE_HATCHING_GLSL
#define RAMUS_STYLE_HATCHING_GLSL
#include "common/style_hash.glsl"

struct HatchingParams {
    float f;                // strokes per unit of U
    float w;                // base width term of Eq. 7
    float l;                // base stroke length (world units of V)
    float s;                // falloff exponent of Eq. 8
    int layers;             // overlaid stroke sets
    float layer_offset;     // offset between layers, in bins
    float tilt;             // o depends on V: o += tilt V
    uint seed;
    float length_variation; // a_l
    float width_variation;  // a_w
};

/// One layer: intensity in [0, 1] (1 = paper, 0 = full ink).
float style_hatching_layer(HatchingParams p, float u, float v, int k, float variation) {
    const float o = float(k) * p.layer_offset / p.f + p.tilt * v;
    const float x = (u + o) * p.f;
    const float b = floor(x);                                   // Eq. 5
    const float uh = x - b;                                     // Eq. 6
    const uint seed = p.seed + uint(k) * 7919u;
    const float r1 = style_hash01(int(b), seed, 1u);
    const float r2 = style_hash01(int(b), seed, 2u);
    const float w = mix(p.w, r2, p.width_variation * variation);
    const float l = max(p.l * (1.0 + p.length_variation * variation * (2.0 * r1 - 1.0)), 1e-6);
    float h = cos(uh * 6.28318530718) * 0.5 + 0.5 + w;         // Eq. 7
    const float t = pow(clamp(v / l, 0.0, 1.0), p.s);           // Eq. 8
    h = (1.0 - t) * h + t;                                      // Eq. 9
    return clamp(h, 0.0, 1.0);
}

float style_hatching(HatchingParams p, float u, float v, float variation) {
    float h = 1.0;
    for (int k = 0; k < p.layers; ++k) {
        h *= style_hatching_layer(p, u, v, k, variation);
    }
    return h;
}

#endif
