#version 460
// Copies 32-bit words between storage buffers (tools/app/frame_renderer.cpp: reading a GPU
// mesh's vertex and index buffers back, which carry no TRANSFER_SRC usage). Grid-stride loop:
// any word count fits the dispatch limits.
layout(local_size_x = 64) in;

layout(std430, set = 0, binding = 0) readonly buffer Src { uint src[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Dst { uint dst[]; };

layout(push_constant) uniform Push {
    uint count;
} pc;

void main() {
    const uint stride = gl_NumWorkGroups.x * 64u;
    for (uint i = gl_GlobalInvocationID.x; i < pc.count; i += stride) {
        dst[i] = src[i];
    }
}
