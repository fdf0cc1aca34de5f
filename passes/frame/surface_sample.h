#pragma once
// One frame's surface on the host, as the temporal metric (coherence_metric.h) and the dump's
// position.pfm need it: the camera and, per pixel (rows top first), the surface's linear view
// depth, its world position and the V the frame was drawn with.
#include "engine/scene/orbit_camera.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace ramus::frame {

struct FrameDump;

struct SurfaceSample {
    std::uint32_t width = 0, height = 0;
    engine::CameraMatrices camera;
    std::vector<float> depth;        ///< linear view depth, 0 on the background
    std::vector<float> v;            ///< V (world units), +inf where no contour seed reached
    std::vector<glm::vec3> position; ///< world position, NaN on the background
    [[nodiscard]] std::size_t pixel(std::uint32_t x, std::uint32_t y) const {
        return std::size_t(y) * width + x;
    }
};

/// The world point on pixel (x, y)'s ray (x, y continuous, pixel centres at +0.5) at linear view
/// depth z (Vulkan NDC: y down), with the camera's inverses computed once.
class PixelUnprojector {
public:
    PixelUnprojector(const engine::CameraMatrices& camera, std::uint32_t width,
                     std::uint32_t height);
    [[nodiscard]] glm::vec3 operator()(float x, float y, float z) const;

private:
    glm::mat4 view_to_world_, clip_to_view_;
    float width_, height_;
};

/// The sample of a taken frame's dump (depth, V, and positions unprojected from the depth).
SurfaceSample surface_sample(const FrameDump& dump);

} // namespace ramus::frame
