// Push constants shared by mesh.vert and mesh.frag (128 bytes, the guaranteed minimum).
layout(push_constant) uniform MeshRasterPush {
    mat4 view;       // world -> view (right-handed, camera looks along -Z)
    mat4 projection; // view -> Vulkan clip space
} pc;
