// The G-buffer normal (passes/mask_depth_pass.h kNormalFormat, R16G16_SNORM): a unit view-space
// normal in two channels by the octahedral mapping (Cigolle et al. 2014, "A Survey of Efficient
// Representations for Independent Unit Vectors"). On lavapipe the raster's cost follows its
// targets' bytes and formats: two SNORM16 channels instead of RGBA16F take ~6 ms off a 1024x768
// frame of the pulmonary tree. passes::decode_view_normal is the host's decoder for readbacks.
#ifndef RAMUS_NORMAL_ENCODING_GLSL
#define RAMUS_NORMAL_ENCODING_GLSL

vec2 normal_sign(vec2 v) { return vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0); }

/// n: unit (or any non-zero) vector -> [-1, 1]^2.
vec2 normal_encode(vec3 n) {
    const vec3 o = n / (abs(n.x) + abs(n.y) + abs(n.z));
    return o.z >= 0.0 ? o.xy : (1.0 - abs(o.yx)) * normal_sign(o.xy);
}

/// [-1, 1]^2 -> unit vector.
vec3 normal_decode(vec2 e) {
    vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
    const float t = max(-n.z, 0.0);
    n.xy += vec2(n.x >= 0.0 ? -t : t, n.y >= 0.0 ? -t : t);
    return normalize(n);
}

#endif
