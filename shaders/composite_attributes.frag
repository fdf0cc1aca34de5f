#version 460
// Surface pixels: the scalar, and "not contour" (V = -1) in the contour (U, V) target.
layout(location = 0) in float v_scalar;
layout(location = 1) in float v_u;
layout(location = 0) out float out_scalar;
layout(location = 1) out vec2 out_contour_uv;

void main() {
    out_scalar = v_scalar;
    out_contour_uv = vec2(v_u, -1.0);
}
