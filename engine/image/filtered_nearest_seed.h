#pragma once
// Brute-force reference for the depth-aware JFA (paper Section 3 "Screen-space: V", Fig. 6, and
// Section 4.2): for every pixel, the contour pixel (seed) it should refer to.
//  - contour pixel: itself (distance 0);
//  - surface pixel at linear depth z: the nearest seed (Euclidean, pixels) among seeds with depth
//    strictly greater than z (farther from the camera), so a pixel never refers to the contour of
//    a nearer, overlapping segment;
//  - background pixel: the seed minimising d_c * d^a (d_c pixel distance, d the seed's depth).
// O(pixels * seeds): meant for small test images.
#include <cstdint>
#include <span>
#include <vector>

namespace ramus::engine::image {

enum class PixelClass : std::uint8_t { Background = 0, Surface = 1, Contour = 2 };

struct FilteredSeedResult {
    int width = 0;
    int height = 0;
    /// Row-major seed index (y*width+x), -1 where no seed is eligible.
    std::vector<std::int32_t> nearest;
    /// Pixel distance to that seed (+inf where none).
    std::vector<float> distance;
};

/// classes, depth: width*height row-major. depth is linear view depth (> 0) for surface and
/// contour pixels; ignored for background. exponent is a in d_c * d^a (the paper uses 3).
/// Throws engine::Error on size mismatches or non-positive dimensions.
FilteredSeedResult filtered_nearest_seed(int width, int height, std::span<const PixelClass> classes,
                                         std::span<const float> depth, float exponent = 3.0f);

/// The background metric d_c * d^a of a candidate, as the reference ranks it.
double background_metric(double pixel_distance, double seed_depth, double exponent);

} // namespace ramus::engine::image
