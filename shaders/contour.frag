#version 460
// Contour pixels (passes/contour_pass.h): the contour mask 1.0 (cleared to 0), their own linear
// depth (the silhouette's, which the JFA's depth filter compares against; cleared to 0) and the
// margin's own (U, V >= 0) for the composite's dashes and arrows (paper 4.4, Fig. 13; cleared to
// (0, -1)); V >= 0 also marks the pixel as contour geometry there.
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
