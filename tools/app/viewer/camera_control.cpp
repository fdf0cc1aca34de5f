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
