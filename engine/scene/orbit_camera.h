#pragma once
// Orbit camera around a bounding box: the eye sits at `distance` from the target (the box centre
// plus target_offset) in the direction given by azimuth (degrees about the up axis) and elevation
// (degrees above the plane normal to the up axis, clamped to ±89). distance <= 0 means "frame the
// box": the smallest distance at which all eight box corners, seen from around the box centre,
// project inside the view with a 5% margin; the offset then pans that framed view (a zero offset,
// the default, gives exactly the un-panned camera).
// Perspective, vertical field of view 35 degrees, Vulkan clip space (y down, depth 0..1),
// right-handed view space (camera looks along -Z; linear view depth is -z_view).
#include "engine/scene/gpu_mesh.h"

#include <glm/glm.hpp>

namespace ramus::engine {

/// Which world axis points up on screen.
enum class UpAxis { Y, Z };

struct OrbitCameraSpec {
    float azimuth_deg = 30.0f;
    float elevation_deg = 20.0f;
    float distance = 0.0f; ///< <= 0: frame the bounds
    float fov_y_deg = 35.0f;
    /// Y: azimuth about +Y, 0 = eye on +Z. Z: azimuth about +Z, 0 = eye on -Y (front view).
    UpAxis up = UpAxis::Y;
    /// Pan: world-space offset of the look-at target from the bounds' centre (orbiting turns
    /// about the offset target). Zero: look at the centre.
    glm::vec3 target_offset{0.0f};
};

struct CameraMatrices {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::vec3 eye{0.0f};
    glm::vec3 target{0.0f}; ///< the look-at point (bounds centre + target_offset)
    float near_plane = 0.1f;
    float far_plane = 100.0f;
    float tan_half_fov_x = 0.0f;
    float tan_half_fov_y = 0.0f;
    float distance = 0.0f; ///< eye to target (after framing)
    /// View depth of the bounds' centre (= distance when the offset is zero or in the image
    /// plane); the near/far planes enclose the bounding sphere about it.
    float center_depth = 0.0f;
};

/// Frame `index` (0-based) of an orbit by `orbit_deg` in total over `frames` frames: the azimuth
/// advances by orbit_deg / frames per frame and the last frame is at the full angle (as the
/// viewer's `--frames N --orbit DEG`, which turns its camera by that step before each frame).
OrbitCameraSpec orbit_frame(const OrbitCameraSpec& start, float orbit_deg, int index, int frames);

/// `spec` with its distance fixed at the one orbit_camera frames the bounds at from spec's view
/// (unchanged when spec.distance > 0): an orbit sequence keeps one distance, where framing each
/// view anew would zoom a little from frame to frame.
OrbitCameraSpec with_framed_distance(const OrbitCameraSpec& spec, const Bounds& bounds,
                                     float aspect);

/// Throws Error for a non-positive aspect ratio or a non-finite spec (offset included).
CameraMatrices orbit_camera(const OrbitCameraSpec& spec, const Bounds& bounds, float aspect);

} // namespace ramus::engine
