#include "passes/frame/screen_region.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ramus::frame {

// The vertices, not the bounding box: the box's projected corners give a rectangle about twice
// the area on the real meshes (the pulmonary tree at 1024x768: 743x628 against 553x458 pixels),
// and every pass over the region pays per pixel.
engine::PixelRegion screen_region(std::span<const glm::vec3> positions,
                                  const engine::CameraMatrices& camera, VkExtent2D extent,
                                  float margin_px) {
    const glm::mat4 m = camera.projection * camera.view;
    // Rows x, y and w of the clip transform (glm is column-major).
    const glm::vec4 rx(m[0][0], m[1][0], m[2][0], m[3][0]);
    const glm::vec4 ry(m[0][1], m[1][1], m[2][1], m[3][1]);
    const glm::vec4 rw(m[0][3], m[1][3], m[2][3], m[3][3]);
    float x0 = std::numeric_limits<float>::max(), y0 = x0;
    float x1 = std::numeric_limits<float>::lowest(), y1 = x1;
    float w_min = std::numeric_limits<float>::max();
    for (const glm::vec3& p : positions) {
        const glm::vec4 h(p, 1.0f);
        const float w = glm::dot(rw, h);
        const float x = glm::dot(rx, h) / w;
        const float y = glm::dot(ry, h) / w;
        w_min = std::min(w_min, w);
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
    }
    // For the perspective projection w is the view depth.
    if (positions.empty() || !(w_min >= camera.near_plane)) {
        return {};
    }
    const auto px = [](float ndc, std::uint32_t size) {
        return (ndc * 0.5f + 0.5f) * float(size);
    };
    const float m_px = std::ceil(margin_px) + 3.0f;
    const float fx0 = std::floor(px(x0, extent.width) - m_px);
    const float fy0 = std::floor(px(y0, extent.height) - m_px);
    const float fx1 = std::ceil(px(x1, extent.width) + m_px);
    const float fy1 = std::ceil(px(y1, extent.height) + m_px);
    if (!(fx1 > 0.0f && fy1 > 0.0f && fx0 < float(extent.width) && fy0 < float(extent.height))) {
        return {}; // nothing on screen
    }
    const int ix0 = int(std::max(0.0f, fx0)), iy0 = int(std::max(0.0f, fy0));
    const int ix1 = int(std::min(float(extent.width), fx1));
    const int iy1 = int(std::min(float(extent.height), fy1));
    return {ix0, iy0, std::uint32_t(ix1 - ix0), std::uint32_t(iy1 - iy0)};
}

} // namespace ramus::frame
