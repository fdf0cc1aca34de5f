#version 460
// Composite attributes (passes/composite_pass.*): the mesh again, carrying the per-vertex scalar
// (binding 1) and U (binding 0's attribute) to the fragment stage.
layout(location = 0) in vec3 in_position;
layout(location = 2) in float in_u;
layout(location = 3) in float in_scalar;

layout(push_constant) uniform Push {
    mat4 view;
    mat4 projection;
} pc;

layout(location = 0) out float v_scalar;
layout(location = 1) out float v_u;

void main() {
    v_scalar = in_scalar;
    v_u = in_u;
    gl_Position = pc.projection * (pc.view * vec4(in_position, 1.0));
}
