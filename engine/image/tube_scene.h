#pragma once
// Procedurally rasterised tubes (capsules) for testing and benchmarking the screen-space V without
// the raster pass: each tube is a screen-space segment with a radius in pixels and a linear view
// depth along its axis; the front surface of a covered pixel lies sqrt(r^2 - d^2) * world_per_px
// nearer than the axis (an orthographic cylinder cross-section). The nearest tube wins a pixel;
// its outer ring (d > r - contour_width) is contour, as the silhouette pass would mark it.
#include "engine/image/filtered_nearest_seed.h"

#include <cstdint>
#include <vector>

namespace ramus::engine::image {

struct Tube {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0; ///< axis end points, pixels (y down)
    float radius_px = 1;
    float depth0 = 1, depth1 = 1; ///< linear view depth of the axis at the two ends (> 0)
};

struct TubeScene {
    int width = 0;
    int height = 0;
    std::vector<PixelClass> classes; ///< row-major
    std::vector<std::uint8_t> mask;  ///< 0 background, 128 surface, 255 contour (mask.png)
    std::vector<float> depth;        ///< linear view depth; 0 on background
    std::vector<std::int32_t> owner; ///< index of the tube a pixel shows, -1 background
};

/// world_per_px converts pixel offsets from the axis into depth (the scene's pixel size).
/// Throws engine::Error for non-positive sizes, radius or depth.
TubeScene rasterize_tubes(int width, int height, const std::vector<Tube>& tubes, float world_per_px,
                          float contour_width = 1.0f);

/// A deterministic branching set of tubes filling a width x height frame (a trunk and two levels
/// of branches, like the built-in vessel tree), radii scaled with the frame height.
std::vector<Tube> demo_tubes(int width, int height);

} // namespace ramus::engine::image
