#version 460
// Contour quads (contour_extract.comp) into the mask: transforms to clip space and hands the
// linear view depth and (U, V) of the contour margin to the fragment stage.
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec2 in_uv;

layout(push_constant) uniform Push {
    mat4 view;
    mat4 projection;
} pc;

layout(location = 0) out float v_depth;
layout(location = 1) out vec2 v_uv;

void main() {
    const vec4 p = pc.view * vec4(in_position, 1.0);
    v_depth = -p.z;
    v_uv = in_uv;
    gl_Position = pc.projection * p;
}
