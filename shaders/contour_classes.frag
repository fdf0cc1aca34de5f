#version 460
// The class mask and V's depth in one image each (passes/contour_pass.h "mask", "v_depth"), for
// the readers that want them so (dumps, benchmarks, tests): 1 (contour) where the quads are
// visible, else 0.5 (surface) where the raster's linear depth is positive, else 0; the quads' own
// depth on contour pixels, the surface depth elsewhere. The frame's own passes read the quads'
// targets and the raster's depth directly, so the graph culls this pass unless something reads
// its images.
layout(set = 0, binding = 0) uniform sampler2D depth_tex;
layout(set = 0, binding = 1) uniform sampler2D contour_mask_tex;
layout(set = 0, binding = 2) uniform sampler2D contour_depth_tex;

layout(location = 0) out float out_mask;
layout(location = 1) out float out_depth;

void main() {
    const ivec2 p = ivec2(gl_FragCoord.xy);
    const float z = texelFetch(depth_tex, p, 0).r;
    const bool contour = texelFetch(contour_mask_tex, p, 0).r > 0.75;
    out_mask = contour ? 1.0 : (z > 0.0 ? 0.5 : 0.0);
    out_depth = contour ? texelFetch(contour_depth_tex, p, 0).r : z;
}
