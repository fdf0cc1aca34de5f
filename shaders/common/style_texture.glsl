// Texture mapping by (U, V) (paper Fig. 23): U and V are world units along and across the
// structure, so a world-space scale (world units per texture repeat) keeps the texture's aspect
// isotropic. The texture's colour is display-encoded and converted to linear (gamma 2).
#ifndef RAMUS_STYLE_TEXTURE_GLSL
#define RAMUS_STYLE_TEXTURE_GLSL

vec2 style_texture_coord(float u, float v, vec2 world_per_repeat) {
    return vec2(u, v) / world_per_repeat;
}

#endif
