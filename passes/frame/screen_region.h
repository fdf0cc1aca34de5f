#pragma once
// The part of a frame a mesh can cover: the passes that need only surface and contour pixels
// (the JFA and the composite without glow or legend) run over it.
#include "engine/core/pixel_region.h"
#include "engine/scene/orbit_camera.h"

#include <span>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

namespace ramus::frame {

/// The pixel rectangle holding the projection of every position plus `margin_px` (the contour
/// quads' extrusion) and 3 pixels for rounding, clamped to the frame; the whole frame
/// (PixelRegion{}) when a position is not in front of the near plane or nothing is on screen.
/// One pass over the positions (for the view's perspective projection).
engine::PixelRegion screen_region(std::span<const glm::vec3> positions,
                                  const engine::CameraMatrices& camera, VkExtent2D extent,
                                  float margin_px);

} // namespace ramus::frame
