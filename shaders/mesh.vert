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
    const vec4 p = pc.view * vec4(in_position, 1.0);
    // The view matrix is a rigid motion, so its rotation part maps normals.
    v_normal = mat3(pc.view) * in_normal;
    v_depth = -p.z;
    v_attribute = in_attribute;
    gl_Position = pc.projection * p;
}
