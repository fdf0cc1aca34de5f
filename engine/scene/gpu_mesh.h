#pragma once
// A triangle mesh on the GPU: interleaved vertices (position, normal, one float attribute) and
// 32-bit indices in device-local buffers, plus the bounding box the camera frames. Built from
// plain spans (the engine never sees geometry::Mesh; tools convert). The positions stay on the
// host too (12 bytes a vertex): the frame bounds each view's screen rectangle with them.
#include "engine/vulkan/buffer.h"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace ramus::engine {

class Context;

/// One vertex as the mesh shaders read it (binding 0, stride 28 bytes): location 0 position
/// (world units), 1 unit normal, 2 the per-vertex attribute (e.g. U; 0 when the mesh has none).
struct MeshVertex {
    std::array<float, 3> position;
    std::array<float, 3> normal;
    float attribute;
};
static_assert(sizeof(MeshVertex) == 28);

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    glm::vec3 center() const { return 0.5f * (min + max); }
    /// Half the diagonal: the radius of the sphere around the box.
    float radius() const;
};

class GpuMesh {
public:
    /// Throws Error for no vertices, no triangles (indices.size() not a positive multiple of 3),
    /// an index out of range or a non-finite position.
    GpuMesh(Context& context, std::span<const MeshVertex> vertices,
            std::span<const std::uint32_t> indices);

    const Buffer& vertex_buffer() const noexcept { return vertices_; }
    const Buffer& index_buffer() const noexcept { return indices_; }
    std::uint32_t vertex_count() const noexcept { return vertex_count_; }
    std::uint32_t index_count() const noexcept { return index_count_; }
    const Bounds& bounds() const noexcept { return bounds_; }
    /// The vertex positions (world units), as uploaded.
    std::span<const glm::vec3> positions() const noexcept { return positions_; }
    /// Range of the attribute over all vertices.
    float attribute_min() const noexcept { return attribute_min_; }
    float attribute_max() const noexcept { return attribute_max_; }

private:
    Buffer vertices_;
    Buffer indices_;
    std::uint32_t vertex_count_ = 0;
    std::uint32_t index_count_ = 0;
    Bounds bounds_;
    std::vector<glm::vec3> positions_;
    float attribute_min_ = 0.0f;
    float attribute_max_ = 0.0f;
};

} // namespace ramus::engine
