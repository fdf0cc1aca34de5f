#version 460
// Mask/depth raster pass: writes the G-buffer the later passes read.
//   location 0 (RG16_SNORM): view-space unit normal facing the camera (common/normal_encoding.glsl)
//   location 1 (R32F):    linear view depth (distance along the view axis, > 0; 0 background:
//                         the surface coverage the later passes test)
//   location 2 (R32F):    the interpolated per-vertex attribute (e.g. U)
#extension GL_GOOGLE_include_directive : require
#include "common/mesh_raster.glsl"

layout(location = 0) in vec3 v_normal;
layout(location = 1) in float v_depth;
layout(location = 2) in float v_attribute;

layout(location = 0) out vec2 out_normal;
layout(location = 1) out float out_depth;
layout(location = 2) out float out_attribute;

void main() {
    out_normal = mesh_raster_normal(v_normal, gl_FrontFacing);
    out_depth = v_depth;
    out_attribute = v_attribute;
}
