// Colour maps of the illustrative styles. Values are display-encoded (sRGB-like) control points;
// callers convert to linear with style_to_linear (gamma 2, matching the output encoding).
//   viridis / inferno: perceptual maps (matplotlib's, sampled at 9 / 10 equidistant points and
//   interpolated linearly); coolwarm: a blue-white-red diverging ramp.
#ifndef RAMUS_STYLE_COLOUR_MAPS_GLSL
#define RAMUS_STYLE_COLOUR_MAPS_GLSL

#include "common/style_bits.h" // RAMUS_COLOUR_MAP_* ids

vec3 style_to_linear(vec3 c) { return c * c; }

vec3 style_viridis(float t) {
    const vec3 k[9] = vec3[9](vec3(0.267, 0.004, 0.329), vec3(0.282, 0.157, 0.471),
                              vec3(0.243, 0.286, 0.537), vec3(0.192, 0.408, 0.557),
                              vec3(0.149, 0.510, 0.557), vec3(0.122, 0.620, 0.537),
                              vec3(0.208, 0.718, 0.475), vec3(0.431, 0.808, 0.345),
                              vec3(0.992, 0.906, 0.145));
    const float x = clamp(t, 0.0, 1.0) * 8.0;
    const int i = min(int(x), 7);
    return mix(k[i], k[i + 1], x - float(i));
}

vec3 style_inferno(float t) {
    const vec3 k[10] = vec3[10](vec3(0.000, 0.000, 0.016), vec3(0.106, 0.047, 0.255),
                                vec3(0.290, 0.047, 0.420), vec3(0.471, 0.110, 0.427),
                                vec3(0.647, 0.173, 0.376), vec3(0.812, 0.267, 0.275),
                                vec3(0.929, 0.412, 0.145), vec3(0.984, 0.608, 0.024),
                                vec3(0.969, 0.820, 0.239), vec3(0.988, 1.000, 0.643));
    const float x = clamp(t, 0.0, 1.0) * 9.0;
    const int i = min(int(x), 8);
    return mix(k[i], k[i + 1], x - float(i));
}

vec3 style_coolwarm(float t) {
    const vec3 low = vec3(0.23, 0.30, 0.75), mid = vec3(0.87, 0.87, 0.87),
               high = vec3(0.71, 0.02, 0.15);
    t = clamp(t, 0.0, 1.0);
    return t < 0.5 ? mix(low, mid, 2.0 * t) : mix(mid, high, 2.0 * t - 1.0);
}

/// A categorical colour per branch id (the `branches` style): hues a golden-ratio turn apart, so
/// neighbouring ids (a parent and its children, numbered breadth first) never look alike; id < 0
/// (no branch) is grey.
vec3 style_branch_colour(float id) {
    if (id < -0.5) {
        return vec3(0.6);
    }
    const float h = fract(0.13 + 0.6180340 * round(id));
    const float s = 0.55 + 0.2 * fract(0.5 * round(id)); // alternate saturation too
    const vec3 k = clamp(abs(mod(h * 6.0 + vec3(0.0, 4.0, 2.0), 6.0) - 3.0) - 1.0, 0.0, 1.0);
    return 0.92 * mix(vec3(1.0), k, s);
}

/// Display-encoded colour of t in [0, 1] under map id.
vec3 style_colour_map(uint id, float t) {
    if (id == RAMUS_COLOUR_MAP_INFERNO) {
        return style_inferno(t);
    }
    if (id == RAMUS_COLOUR_MAP_COOLWARM) {
        return style_coolwarm(t);
    }
    return style_viridis(t);
}

#endif
