#include "tools/app/viewer/camera_control.h"

#include <algorithm>
#include <cmath>

namespace ramus::app::viewer {

void CameraControl::drag(double dx_pixels, double dy_pixels) {
    orbit(static_cast<float>(dx_pixels) * kDegreesPerPixel,
          static_cast<float>(dy_pixels) * kDegreesPerPixel);
}

void CameraControl::orbit(float azimuth_deg, float elevation_deg) {
    spec_.azimuth_deg = std::fmod(spec_.azimuth_deg + azimuth_deg, 360.0f);
    spec_.elevation_deg = std::clamp(spec_.elevation_deg + elevation_deg, -89.0f, 89.0f);
}

void CameraControl::zoom(double notches) {
    zoom_ =
        std::clamp(zoom_ * std::pow(kZoomStep, static_cast<float>(notches)), kMinZoom, kMaxZoom);
}

void CameraControl::pan(double dx_pixels, double dy_pixels, const engine::CameraMatrices& camera,
                        std::uint32_t height_pixels) {
    if (height_pixels == 0 || !std::isfinite(dx_pixels) || !std::isfinite(dy_pixels)) {
        return;
    }
    const float world_per_pixel =
        2.0f * camera.tan_half_fov_y * camera.distance / static_cast<float>(height_pixels);
    // Rows of the view rotation: the camera's right and up axes in world space.
    const glm::vec3 right(camera.view[0][0], camera.view[1][0], camera.view[2][0]);
    const glm::vec3 up(camera.view[0][1], camera.view[1][1], camera.view[2][1]);
    // The scene follows the cursor, so the target moves the other way (screen y points down).
    const glm::vec3 delta = world_per_pixel * (-static_cast<float>(dx_pixels) * right +
                                               static_cast<float>(dy_pixels) * up);
    if (std::isfinite(delta.x) && std::isfinite(delta.y) && std::isfinite(delta.z)) {
        spec_.target_offset += delta;
    }
}

void CameraControl::reset() {
    spec_ = initial_;
    zoom_ = 1.0f;
}

engine::OrbitCameraSpec CameraControl::spec(float framed_distance) const {
    engine::OrbitCameraSpec s = spec_;
    if (zoom_ != 1.0f && framed_distance > 0.0f) {
        s.distance = framed_distance * zoom_;
    }
    return s;
}

} // namespace ramus::app::viewer
