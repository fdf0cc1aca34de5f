#version 460
// Seeds the mask from the raster pass before the contour quads are drawn over it: 0.5 (surface)
// where the linear depth is positive, 0 (background) elsewhere; copies the depth; "no contour
// geometry" (V = -1) in the contour (U, V) target.
layout(set = 0, binding = 0) uniform sampler2D depth_tex;

layout(location = 0) out float out_mask;
layout(location = 1) out float out_depth;
layout(location = 2) out vec2 out_contour_uv;

void main() {
    const float z = texelFetch(depth_tex, ivec2(gl_FragCoord.xy), 0).r;
    out_mask = z > 0.0 ? 0.5 : 0.0;
    out_depth = z;
    out_contour_uv = vec2(0.0, -1.0);
}
