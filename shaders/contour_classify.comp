#version 460
// Contour geometry, step 2 (passes/contour_pass.*): lists the triangles whose facing values
// s = <n, v_cam> change sign (a few percent of them). lavapipe runs a shader's branches masked for
// every lane, so a triangle without a crossing costs contour_extract.comp's whole body there; this
// pass keeps the per-triangle work to three indices and three facing values and hands the list to
// an indirect dispatch of the extraction.
layout(local_size_x = 64) in;

layout(std430, set = 0, binding = 0) readonly buffer Indices { uint indices[]; };
layout(std430, set = 0, binding = 1) readonly buffer Facing { float facing[]; };
layout(std430, set = 0, binding = 2) buffer List {
    uint groups_x; // VkDispatchIndirectCommand of the extraction (64 entries per group)
    uint groups_y;
    uint groups_z;
    uint count; // crossing triangles found (may exceed the capacity)
    uint triangles[];
} list;

layout(push_constant) uniform Push {
    uint triangle_count;
    uint capacity; // entries list.triangles holds
} pc;

void main() {
    const uint t = gl_GlobalInvocationID.x;
    if (t >= pc.triangle_count) {
        return;
    }
    const float s0 = facing[indices[3 * t]];
    const float s1 = facing[indices[3 * t + 1]];
    const float s2 = facing[indices[3 * t + 2]];
    // s == 0 counts as positive, as in contour_extract.comp.
    if ((s0 >= 0.0) == (s1 >= 0.0) && (s1 >= 0.0) == (s2 >= 0.0)) {
        return;
    }
    const uint i = atomicAdd(list.count, 1u);
    if (i < pc.capacity) {
        list.triangles[i] = t;
        atomicMax(list.groups_x, i / 64u + 1u);
    }
}
