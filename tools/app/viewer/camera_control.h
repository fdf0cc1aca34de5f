#pragma once
// Mouse/key control of the viewer's orbit camera (engine/scene/orbit_camera.h): left drag orbits
// (kDegreesPerPixel per pixel: right = azimuth up, down = elevation up, clamped to ±89), the wheel
// and +/- zoom (factor kZoomStep per notch, within [kMinZoom, kMaxZoom] of the framed distance),
// arrow keys orbit by kKeyStepDeg, middle or shift+left drag and shift+arrows (kKeyPanPixels) pan,
// R resets. With zoom 1 the spec keeps distance 0 ("frame the mesh") and with no pan a zero
// target offset, so an unmoved view is exactly the one `ramus render --camera az,el` draws.
//
// Pan moves the orbit target in the image plane by world units per pixel at the target's depth
// (2 tan(fov_y/2) distance / height), so a point at the target's depth follows the cursor exactly
// at any zoom; orbiting then turns about the moved target.
#include "engine/scene/orbit_camera.h"

#include <cstdint>

namespace ramus::app::viewer {

inline constexpr float kDegreesPerPixel = 0.25f;
inline constexpr float kZoomStep = 0.9f;
inline constexpr float kMinZoom = 0.05f;
inline constexpr float kMaxZoom = 20.0f;
inline constexpr float kKeyStepDeg = 5.0f;
inline constexpr float kKeyPanPixels = 20.0f;

class CameraControl {
public:
    explicit CameraControl(const engine::OrbitCameraSpec& initial)
        : initial_(initial), spec_(initial) {}

    void drag(double dx_pixels, double dy_pixels);
    /// Orbit by degrees about the up axis (the --orbit animation).
    void orbit(float azimuth_deg, float elevation_deg = 0.0f);
    /// Wheel notches: positive = closer.
    void zoom(double notches);
    /// Pans so that what lies at the target's depth moves by (dx, dy) pixels (x right, y down) in
    /// a frame of `height_pixels` rows seen through `camera` (the matrices of the current spec).
    /// Non-finite or zero-height input is ignored.
    void pan(double dx_pixels, double dy_pixels, const engine::CameraMatrices& camera,
             std::uint32_t height_pixels);
    void reset();

    /// The spec to render with; `framed_distance` is orbit_camera's framing distance for this
    /// mesh and aspect (used only when zoomed).
    engine::OrbitCameraSpec spec(float framed_distance) const;
    const engine::OrbitCameraSpec& angles() const noexcept { return spec_; }
    float zoom_factor() const noexcept { return zoom_; }

private:
    engine::OrbitCameraSpec initial_;
    engine::OrbitCameraSpec spec_;
    float zoom_ = 1.0f;
};

} // namespace ramus::app::viewer
