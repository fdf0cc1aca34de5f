#version 460
// Contour quads (passes/contour_pass.* "contour.quads": vec3 position, vec2 (U, V)) into the
// composite attributes: the margin's own (U, V) for dashes and decals (paper 4.4, Fig. 13).
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec2 in_uv;

layout(push_constant) uniform Push {
    mat4 view;
    mat4 projection;
} pc;

layout(location = 0) out vec2 v_uv;

void main() {
    v_uv = in_uv;
    gl_Position = pc.projection * (pc.view * vec4(in_position, 1.0));
}
