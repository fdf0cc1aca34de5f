#include "engine/scene/gpu_mesh.h"

#include "engine/core/error.h"
#include "engine/vulkan/transfer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace ramus::engine {

float Bounds::radius() const {
    // In double: the squared extent of a mesh in units of 1e20 overflows float.
    const glm::dvec3 d = glm::dvec3(max) - glm::dvec3(min);
    return static_cast<float>(0.5 * std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z));
}

GpuMesh::GpuMesh(Context& context, std::span<const MeshVertex> vertices,
                 std::span<const std::uint32_t> indices) {
    if (vertices.empty()) {
        throw Error("mesh has no vertices");
    }
    if (indices.empty() || indices.size() % 3 != 0) {
        throw Error("mesh has no triangles");
    }
    if (vertices.size() > std::numeric_limits<std::uint32_t>::max() ||
        indices.size() > std::numeric_limits<std::uint32_t>::max()) {
        throw Error("mesh too large for 32-bit indices");
    }
    for (std::uint32_t index : indices) {
        if (index >= vertices.size()) {
            throw Error("mesh index " + std::to_string(index) + " out of range");
        }
    }
    bounds_.min = glm::vec3(std::numeric_limits<float>::max());
    bounds_.max = glm::vec3(std::numeric_limits<float>::lowest());
    attribute_min_ = std::numeric_limits<float>::max();
    attribute_max_ = std::numeric_limits<float>::lowest();
    positions_.reserve(vertices.size());
    for (const MeshVertex& v : vertices) {
        const glm::vec3 p(v.position[0], v.position[1], v.position[2]);
        positions_.push_back(p);
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
            throw Error("mesh has a non-finite vertex position");
        }
        bounds_.min = glm::min(bounds_.min, p);
        bounds_.max = glm::max(bounds_.max, p);
        if (std::isfinite(v.attribute)) {
            attribute_min_ = std::min(attribute_min_, v.attribute);
            attribute_max_ = std::max(attribute_max_, v.attribute);
        }
    }
    if (attribute_min_ > attribute_max_) {
        attribute_min_ = attribute_max_ = 0.0f;
    }
    vertex_count_ = static_cast<std::uint32_t>(vertices.size());
    index_count_ = static_cast<std::uint32_t>(indices.size());
    vertices_ = create_device_buffer(context, std::as_bytes(vertices),
                                     VK_BUFFER_USAGE_VERTEX_BUFFER_BIT |
                                         VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    indices_ =
        create_device_buffer(context, std::as_bytes(indices),
                             VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
}

} // namespace ramus::engine
