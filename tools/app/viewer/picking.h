#pragma once
// Picking a surface vertex under the cursor: the camera ray through the pixel centre is
// intersected with every triangle (Möller–Trumbore, nearest hit), and the hit triangle's
// corner nearest to the hit point is returned. Brute force on the CPU: ~2 ms per 100k triangles,
// once per click.
#include "engine/scene/orbit_camera.h"
#include "geometry/mesh/mesh.h"

#include <cstdint>
#include <optional>

namespace ramus::app::viewer {

/// Pixel (x, y) of a width×height view (y down, like the window). nullopt when the ray misses.
std::optional<int> pick_vertex(const geometry::Mesh& mesh, const engine::CameraMatrices& camera,
                               double x, double y, std::uint32_t width, std::uint32_t height);

/// Projects a world point to window pixels; nullopt behind the camera.
std::optional<glm::vec2> project_point(const engine::CameraMatrices& camera, const glm::vec3& p,
                                       std::uint32_t width, std::uint32_t height);

} // namespace ramus::app::viewer
