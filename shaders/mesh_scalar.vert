#version 460
// Mask/depth raster pass with a per-vertex scalar (passes/mask_depth_pass.*): mesh.vert plus the
// scalar of vertex binding 1 (one float per vertex), so the composite's scalar comes out of the
// same raster instead of a second one.
#extension GL_GOOGLE_include_directive : require
#include "common/mesh_raster.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in float in_attribute;
layout(location = 3) in float in_scalar;

layout(location = 0) out vec3 v_normal;
layout(location = 1) out float v_depth;
layout(location = 2) out float v_attribute;
layout(location = 3) out float v_scalar;

void main() {
    v_attribute = in_attribute;
    v_scalar = in_scalar;
    gl_Position = mesh_raster_vertex(in_position, in_normal, v_normal, v_depth);
}
