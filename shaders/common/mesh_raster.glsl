// Shared by the mask/depth raster shaders (mesh.{vert,frag}, mesh_scalar.{vert,frag};
// passes/mask_depth_pass.*): push constants (128 bytes, the guaranteed minimum), the vertex
// transform and the fragment normal, so the two variants cannot drift apart.
#include "common/normal_encoding.glsl"
layout(push_constant) uniform MeshRasterPush {
    mat4 view;       // world -> view (right-handed, camera looks along -Z)
    mat4 projection; // view -> Vulkan clip space
} pc;

/// Clip position; the view-space normal and linear view depth for the fragment stage.
vec4 mesh_raster_vertex(vec3 position, vec3 normal, out vec3 view_normal, out float view_depth) {
    const vec4 p = pc.view * vec4(position, 1.0);
    // The view matrix is a rigid motion, so its rotation part maps normals.
    view_normal = mat3(pc.view) * normal;
    view_depth = -p.z;
    return pc.projection * p;
}

/// The G-buffer normal (common/normal_encoding.glsl): unit, facing the camera.
vec2 mesh_raster_normal(vec3 view_normal, bool front_facing) {
    const float len = length(view_normal);
    vec3 n = len > 1e-20 ? view_normal / len : vec3(0.0, 0.0, 1.0);
    // Back faces (seen inside open tubes) are lit from the viewer's side.
    if (!front_facing) {
        n = -n;
    }
    return normal_encode(n);
}
