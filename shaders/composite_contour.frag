#version 460
// Contour pixels: no scalar (0), the margin's (U, V >= 0).
layout(location = 0) in vec2 v_uv;
layout(location = 0) out float out_scalar;
layout(location = 1) out vec2 out_contour_uv;

void main() {
    out_scalar = 0.0;
    out_contour_uv = vec2(v_uv.x, max(v_uv.y, 0.0));
}
