#version 460
// Contour pixels: mask 1.0 (mask.png 255), their own linear depth (the silhouette's, which the
// JFA's depth filter compares against). The margin's (U, V) reach the fragment stage for
// compositing passes that draw the quads themselves.
layout(location = 0) in float v_depth;
layout(location = 1) in vec2 v_uv;

layout(location = 0) out float out_mask;
layout(location = 1) out float out_depth;

void main() {
    out_mask = 1.0;
    out_depth = v_depth;
}
