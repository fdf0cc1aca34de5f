#version 460
// mesh_scalar.frag with the scalar flat (mesh_scalar_flat.vert): mesh.frag's three targets plus
//   location 3 (R32F):    the provoking vertex's scalar (0 background: the clear value)
#extension GL_GOOGLE_include_directive : require
#include "common/mesh_raster.glsl"

layout(location = 0) in vec3 v_normal;
layout(location = 1) in float v_depth;
layout(location = 2) in float v_attribute;
layout(location = 3) flat in float v_scalar;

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
