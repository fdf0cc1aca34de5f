#version 460
// Contour geometry (paper Section 5 "Contour generation", Fig. 13; DESIGN.md frame step 2) as a
// compute pass instead of a geometry shader, dispatched indirectly over the triangles that
// contour_classify.comp listed: per triangle, s_i = <n_i, v_cam(p_i)> at its three
// vertices (v_cam: unit vector from the vertex to the eye, or the constant view direction for an
// orthographic camera; contour_facing.comp computes it per vertex); where s changes sign along two
// edges, one quad is emitted: the two
// crossing points (V = 0) and the same points extruded by d along the interpolated normal
// (V = d; d is at least min_extrusion_px pixels at the crossing's depth), with U interpolated. Quads go to a vertex buffer as two triangles (6 vertices of
// vec3 position + vec2 (U, V)); the indirect draw's vertexCount grows by atomicMax so it never
// counts vertices beyond the buffer's capacity.
layout(local_size_x = 64) in;

// engine::MeshVertex: position xyz, normal xyz, attribute (7 floats).
layout(std430, set = 0, binding = 0) readonly buffer Vertices { float vertices[]; };
layout(std430, set = 0, binding = 1) readonly buffer Indices { uint indices[]; };
layout(std430, set = 0, binding = 2) writeonly buffer Quads { float quads[]; };
layout(std430, set = 0, binding = 4) readonly buffer Facing { float facing[]; };
layout(std430, set = 0, binding = 5) readonly buffer List {
    uint groups_x, groups_y, groups_z; // this dispatch's size
    uint count; // crossing triangles found (may exceed the capacity)
    uint triangles[];
} list;
layout(std430, set = 0, binding = 3) buffer Args {
    uint vertex_count; // VkDrawIndirectCommand
    uint instance_count;
    uint first_vertex;
    uint first_instance;
    uint allocated; // quad vertices claimed so far (may exceed the capacity)
} args;

layout(push_constant) uniform Push {
    uint list_capacity; // entries list.triangles holds
    uint capacity;  // quad vertices the buffer holds
    float extrusion; // d, world units
    vec4 depth_row;  // linear view depth z = -(dot(depth_row.xyz, p) + depth_row.w)
    float min_extrusion_px; // d >= min_extrusion_px * (pixel_scale * z + pixel_offset)
    float pixel_scale;
    float pixel_offset;
} pc;

/// The extrusion at a crossing point: at least min_extrusion_px pixels wide on screen.
float extrusion_at(vec3 p) {
    const float z = -(dot(pc.depth_row.xyz, p) + pc.depth_row.w);
    return max(pc.extrusion, pc.min_extrusion_px * (pc.pixel_scale * max(z, 0.0) + pc.pixel_offset));
}

vec3 position(uint v) { return vec3(vertices[7 * v], vertices[7 * v + 1], vertices[7 * v + 2]); }
vec3 normal(uint v) { return vec3(vertices[7 * v + 3], vertices[7 * v + 4], vertices[7 * v + 5]); }
float attribute_of(uint v) { return vertices[7 * v + 6]; }

void put(uint slot, vec3 p, float u, float v) {
    quads[5 * slot] = p.x;
    quads[5 * slot + 1] = p.y;
    quads[5 * slot + 2] = p.z;
    quads[5 * slot + 3] = u;
    quads[5 * slot + 4] = v;
}

void main() {
    const uint entry = gl_GlobalInvocationID.x;
    if (entry >= min(list.count, pc.list_capacity)) {
        return;
    }
    const uint t = list.triangles[entry];
    const uint id[3] = uint[3](indices[3 * t], indices[3 * t + 1], indices[3 * t + 2]);
    const float s[3] = float[3](facing[id[0]], facing[id[1]], facing[id[2]]);
    // s == 0 counts as positive (below); every listed triangle has a crossing.
    vec3 p[3];
    vec3 n[3];
    float a[3];
    for (int i = 0; i < 3; ++i) {
        p[i] = position(id[i]);
        n[i] = normal(id[i]);
        a[i] = attribute_of(id[i]);
    }
    // Crossings on edges (0,1), (1,2), (2,0): each vertex sits on exactly one side, so a triangle
    // has zero or two crossings.
    vec3 cp[2];
    vec3 cn[2];
    float cu[2];
    int found = 0;
    for (int e = 0; e < 3; ++e) {
        const int i = e, j = (e + 1) % 3;
        if ((s[i] >= 0.0) != (s[j] >= 0.0) && found < 2) {
            const float f = s[i] / (s[i] - s[j]);
            cp[found] = mix(p[i], p[j], f);
            cn[found] = normalize(mix(n[i], n[j], f));
            cu[found] = mix(a[i], a[j], f);
            ++found;
        }
    }
    if (found != 2) {
        return;
    }
    const uint base = atomicAdd(args.allocated, 6u);
    if (base + 6u > pc.capacity) {
        return;
    }
    const float da = extrusion_at(cp[0]), db = extrusion_at(cp[1]);
    const vec3 a0 = cp[0], b0 = cp[1];
    const vec3 a1 = cp[0] + da * cn[0], b1 = cp[1] + db * cn[1];
    put(base + 0u, a0, cu[0], 0.0);
    put(base + 1u, b0, cu[1], 0.0);
    put(base + 2u, b1, cu[1], db);
    put(base + 3u, a0, cu[0], 0.0);
    put(base + 4u, b1, cu[1], db);
    put(base + 5u, a1, cu[0], da);
    atomicMax(args.vertex_count, base + 6u);
}
