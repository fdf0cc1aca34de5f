// Depth-dependent glow in the background (paper 4.2, Figs. 9 and 10): a background pixel's
// depth-aware JFA seed minimises m = d_c (d / d_ref)^a (d_c the pixel distance to the contour
// seed, d its linear depth, a = 3 by default), so nearer structures own more background. The
// glow covers m < radius: in pixels its radius is radius (d_ref / d)^a, larger for nearer
// structures. Returns the glow intensity in [0, 1] (quadratic falloff).
#ifndef RAMUS_STYLE_GLOW_GLSL
#define RAMUS_STYLE_GLOW_GLSL

float style_glow_metric(float d_c, float depth, float depth_ref, float a) {
    return d_c * pow(depth / depth_ref, a);
}

float style_glow(float metric, float radius) {
    const float g = clamp(1.0 - metric / radius, 0.0, 1.0);
    return g * g;
}

#endif
