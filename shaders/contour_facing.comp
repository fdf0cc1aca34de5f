#version 460
// Contour geometry, step 1 (passes/contour_pass.*): s_i = <n_i, v_cam(p_i)> once per vertex, so
// the per-triangle step loads three floats for the common triangle without a crossing instead of
// three vertices (lavapipe's cost follows the values loaded, LAVAPIPE.md).
layout(local_size_x = 64) in;

// engine::MeshVertex: position xyz, normal xyz, attribute (7 floats).
layout(std430, set = 0, binding = 0) readonly buffer Vertices { float vertices[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Facing { float facing[]; };

layout(push_constant) uniform Push {
    vec4 eye;      // xyz: eye position (perspective); w: 1 perspective, 0 orthographic
    vec4 view_dir; // xyz: unit direction from the scene towards the eye (orthographic)
    uint vertex_count;
} pc;

void main() {
    const uint v = gl_GlobalInvocationID.x;
    if (v >= pc.vertex_count) {
        return;
    }
    const vec3 p = vec3(vertices[7 * v], vertices[7 * v + 1], vertices[7 * v + 2]);
    const vec3 n = vec3(vertices[7 * v + 3], vertices[7 * v + 4], vertices[7 * v + 5]);
    // Scaled by its largest component before normalizing: |eye - p|^2 would overflow float for
    // meshes in units of 1e20 (and underflow at 1e-20).
    const vec3 d = pc.eye.xyz - p;
    const float big = max(max(abs(d.x), abs(d.y)), max(abs(d.z), 1e-30));
    const vec3 to_eye = pc.eye.w > 0.5 ? normalize(d / big) : pc.view_dir.xyz;
    facing[v] = dot(n, to_eye);
}
