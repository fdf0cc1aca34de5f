#version 460
// Mask/depth raster pass with a per-vertex scalar: mesh.frag's three targets plus
//   location 3 (R32F):    the interpolated per-vertex scalar (0 background: the clear value)
#extension GL_GOOGLE_include_directive : require
#include "common/mesh_raster.glsl"

layout(location = 0) in vec3 v_normal;
layout(location = 1) in float v_depth;
layout(location = 2) in float v_attribute;
layout(location = 3) in float v_scalar;

layout(location = 0) out vec2 out_normal;
layout(location = 1) out float out_depth;
layout(location = 2) out float out_attribute;
layout(location = 3) out float out_scalar;

void main() {
    out_normal = mesh_raster_normal(v_normal, gl_FrontFacing);
    out_depth = v_depth;
    out_attribute = v_attribute;
    out_scalar = v_scalar;
}
