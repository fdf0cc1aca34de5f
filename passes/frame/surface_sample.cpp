#include "passes/frame/surface_sample.h"

#include "passes/frame/frame_dump.h"

#include <cstring>
#include <limits>

namespace ramus::frame {

PixelUnprojector::PixelUnprojector(const engine::CameraMatrices& camera, std::uint32_t width,
                                   std::uint32_t height)
    : view_to_world_(glm::inverse(camera.view)), clip_to_view_(glm::inverse(camera.projection)),
      width_(float(width)), height_(float(height)) {}

glm::vec3 PixelUnprojector::operator()(float x, float y, float z) const {
    const float ndc_x = x / width_ * 2.0f - 1.0f;
    const float ndc_y = y / height_ * 2.0f - 1.0f;
    // A point on the pixel's ray (any depth), scaled onto the plane at view depth z.
    const glm::vec4 v = clip_to_view_ * glm::vec4(ndc_x, ndc_y, 0.5f, 1.0f);
    const glm::vec3 ray = glm::vec3(v) / v.w;
    return glm::vec3(view_to_world_ * glm::vec4(ray * (z / -ray.z), 1.0f));
}

SurfaceSample surface_sample(const FrameDump& dump) {
    SurfaceSample s;
    s.width = dump.extent.width;
    s.height = dump.extent.height;
    s.camera = dump.camera;
    const std::size_t n = std::size_t(s.width) * s.height;
    s.depth.resize(n);
    s.v.resize(n);
    std::memcpy(s.depth.data(), dump.buffers[kDumpDepth].mapped(), 4 * n);
    std::memcpy(s.v.data(), dump.buffers[kDumpV].mapped(), 4 * n);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    s.position.assign(n, glm::vec3(nan));
    const PixelUnprojector unproject(s.camera, s.width, s.height);
    for (std::size_t i = 0; i < n; ++i) {
        if (s.depth[i] > 0.0f) {
            s.position[i] =
                unproject(float(i % s.width) + 0.5f, float(i / s.width) + 0.5f, s.depth[i]);
        }
    }
    return s;
}

} // namespace ramus::frame
