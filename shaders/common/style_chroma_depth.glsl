// Pseudo chroma-depth (paper 4.4, Figs. 16 and 17; Behrendt et al. 2017): the hue runs from red
// (near) through yellow, green and cyan to blue (far) with full saturation, so depth reads as
// colour. t = 0 near, 1 far; returns linear RGB.
#ifndef RAMUS_STYLE_CHROMA_DEPTH_GLSL
#define RAMUS_STYLE_CHROMA_DEPTH_GLSL

vec3 style_chroma_depth(float t) {
    const float h = clamp(t, 0.0, 1.0) * 4.0; // 0 red, 1 yellow, 2 green, 3 cyan, 4 blue
    const vec3 c = clamp(vec3(2.0 - h, h < 2.0 ? h : 4.0 - h, h - 2.0), 0.0, 1.0);
    return c * c;
}

#endif
