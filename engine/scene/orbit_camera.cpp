#include "engine/scene/orbit_camera.h"

#include "engine/core/error.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

namespace ramus::engine {

OrbitCameraSpec orbit_frame(const OrbitCameraSpec& start, float orbit_deg, int index, int frames) {
    OrbitCameraSpec spec = start;
    if (frames > 0) {
        spec.azimuth_deg += orbit_deg * static_cast<float>(index + 1) / static_cast<float>(frames);
    }
    return spec;
}

CameraMatrices orbit_camera(const OrbitCameraSpec& spec, const Bounds& bounds, float aspect) {
    if (!(aspect > 0.0f) || !std::isfinite(aspect)) {
        throw Error("camera aspect ratio must be positive");
    }
    if (!std::isfinite(spec.azimuth_deg) || !std::isfinite(spec.elevation_deg) ||
        !std::isfinite(spec.distance) || !(spec.fov_y_deg > 1.0f && spec.fov_y_deg < 170.0f) ||
        !std::isfinite(spec.target_offset.x) || !std::isfinite(spec.target_offset.y) ||
        !std::isfinite(spec.target_offset.z)) {
        throw Error("camera parameters must be finite (field of view in (1, 170) degrees)");
    }
    CameraMatrices cam;
    const glm::vec3 center = bounds.center();
    // A degenerate (point) mesh still gets a usable frame.
    const glm::dvec3 c(center);
    const double center_norm = std::sqrt(c.x * c.x + c.y * c.y + c.z * c.z); // double: no overflow
    const float radius = std::max(bounds.radius(), 1e-6f * (1.0f + float(center_norm)));
    cam.tan_half_fov_y = std::tan(glm::radians(spec.fov_y_deg) * 0.5f);
    cam.tan_half_fov_x = cam.tan_half_fov_y * aspect;
    const float az = glm::radians(spec.azimuth_deg);
    const float el = glm::radians(std::clamp(spec.elevation_deg, -89.0f, 89.0f));
    const glm::vec3 world_up =
        spec.up == UpAxis::Y ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(0.0f, 0.0f, 1.0f);
    const glm::vec3 dir =
        spec.up == UpAxis::Y
            ? glm::vec3(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az))
            : glm::vec3(std::cos(el) * std::sin(az), -std::cos(el) * std::cos(az), std::sin(el));
    if (spec.distance > 0.0f) {
        cam.distance = spec.distance;
    } else {
        // The smallest distance at which every box corner lies inside both half-angles: a
        // corner at (x, y) across and z towards the eye (camera basis, box centre as origin)
        // needs d >= z + |x| / tan_x and d >= z + |y| / tan_y. 5% margin on the tangents.
        const glm::vec3 forward = -dir;
        const glm::vec3 right = glm::normalize(glm::cross(forward, world_up));
        const glm::vec3 up = glm::cross(right, forward);
        const float tx = cam.tan_half_fov_x / 1.05f;
        const float ty = cam.tan_half_fov_y / 1.05f;
        float d = 0.0f;
        for (int i = 0; i < 8; ++i) {
            const glm::vec3 corner((i & 1) ? bounds.max.x : bounds.min.x,
                                   (i & 2) ? bounds.max.y : bounds.min.y,
                                   (i & 4) ? bounds.max.z : bounds.min.z);
            const glm::vec3 r = corner - center;
            const float z = glm::dot(r, dir);
            d = std::max(
                {d, z + std::abs(glm::dot(r, right)) / tx, z + std::abs(glm::dot(r, up)) / ty});
        }
        // Never inside the bounding sphere (keeps the near plane in front of the mesh).
        cam.distance = std::max(d, 1.01f * radius);
    }
    cam.target = center + spec.target_offset;
    cam.eye = cam.target + cam.distance * dir;
    // View and projection in double, then rounded: their float forms square world lengths
    // (|target - eye|^2, near * far), which overflow for meshes in units of 1e20.
    cam.view =
        glm::mat4(glm::lookAtRH(glm::dvec3(cam.eye), glm::dvec3(cam.target), glm::dvec3(world_up)));
    // Depth of the centre: distance + offset·dir (exactly distance for a zero offset).
    cam.center_depth = cam.distance + glm::dot(spec.target_offset, dir);
    cam.far_plane = std::max(cam.center_depth + 1.1f * radius, std::numeric_limits<float>::min());
    cam.near_plane = std::max(cam.center_depth - 1.1f * radius, 1e-3f * cam.far_plane);
    cam.projection =
        glm::mat4(glm::perspectiveRH_ZO(glm::radians(double(spec.fov_y_deg)), double(aspect),
                                        double(cam.near_plane), double(cam.far_plane)));
    cam.projection[1][1] *= -1.0f; // Vulkan clip space: y points down.
    return cam;
}

OrbitCameraSpec with_framed_distance(const OrbitCameraSpec& spec, const Bounds& bounds,
                                     float aspect) {
    OrbitCameraSpec fixed = spec;
    if (!(spec.distance > 0.0f)) {
        fixed.distance = orbit_camera(spec, bounds, aspect).distance;
    }
    return fixed;
}

} // namespace ramus::engine
