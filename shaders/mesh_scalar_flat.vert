#version 460
// mesh_scalar.vert with the scalar not interpolated (flat: the provoking vertex's value), for
// categorical scalars such as the vessel tree's branch ids (the `branches` style): interpolating
// ids 3 and 7 would paint a branch 5 between them.
#extension GL_GOOGLE_include_directive : require
#include "common/mesh_raster.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in float in_attribute;
layout(location = 3) in float in_scalar;

layout(location = 0) out vec3 v_normal;
layout(location = 1) out float v_depth;
layout(location = 2) out float v_attribute;
layout(location = 3) flat out float v_scalar;

void main() {
    v_attribute = in_attribute;
    v_scalar = in_scalar;
    gl_Position = mesh_raster_vertex(in_position, in_normal, v_normal, v_depth);
}
