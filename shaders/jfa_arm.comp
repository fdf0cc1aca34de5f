#version 460
// Arms the full JFA steps after a capped JFA (passes/jfa_pass.*): each step's indirect dispatch
// gets its workgroup count when jfa_check.comp found the cap too short, zero otherwise.
layout(local_size_x = 1) in;

layout(std430, set = 0, binding = 0) buffer Fallback {
    uint needed;
    uint step_count;
    uint pad0, pad1;
    // Per step: VkDispatchIndirectCommand (x, y, z) and, in w, the x count of the full step.
    uvec4 steps[];
} fallback;

void main() {
    for (uint i = 0; i < fallback.step_count; ++i) {
        fallback.steps[i].x = fallback.needed != 0u ? fallback.steps[i].w : 0u;
    }
}
