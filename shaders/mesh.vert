#version 460
// Mask/depth raster pass (passes/mask_depth_pass.*): transforms the mesh to clip space and hands
// the view-space normal, linear view depth and the per-vertex attribute to the fragment stage.
#extension GL_GOOGLE_include_directive : require
#include "common/mesh_raster.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in float in_attribute;

layout(location = 0) out vec3 v_normal;
layout(location = 1) out float v_depth;
layout(location = 2) out float v_attribute;

void main() {
    v_attribute = in_attribute;
    gl_Position = mesh_raster_vertex(in_position, in_normal, v_normal, v_depth);
}
