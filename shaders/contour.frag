#version 460
// Contour pixels: mask 1.0 (mask.png 255), their own linear depth (the silhouette's, which the
// JFA's depth filter compares against) and the margin's own (U, V >= 0) for the composite's
// dashes and arrows (paper 4.4, Fig. 13); V >= 0 also marks the pixel as contour geometry there.
layout(location = 0) in float v_depth;
layout(location = 1) in vec2 v_uv;

layout(location = 0) out float out_mask;
layout(location = 1) out float out_depth;
layout(location = 2) out vec2 out_contour_uv;

void main() {
    out_mask = 1.0;
    out_depth = v_depth;
    out_contour_uv = vec2(v_uv.x, max(v_uv.y, 0.0));
}
