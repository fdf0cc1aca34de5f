// The project's arrow decal, procedural (no image file): in local decal coordinates a in [0, 1)
// along the flow (+U, i.e. along grad U) and c in [-1, 1] across, a shaft and a triangular head
// pointing towards +a. Used on the surface in (U, V) cells (paper Fig. 14 bottom) and inside the
// contour margin (Fig. 14 top). Returns coverage in [0, 1] with about one pixel of antialiasing
// given the size of one pixel in local units (px_a, px_c).
#ifndef RAMUS_STYLE_DECALS_GLSL
#define RAMUS_STYLE_DECALS_GLSL

float style_arrow(float a, float c, float px_a, float px_c) {
    const float ac = abs(c);
    // Signed distances (local units, negative inside), converted to pixels per axis.
    const float shaft = max(max((0.12 - a) / px_a, (a - 0.62) / px_a), (ac - 0.16) / px_c);
    const float head_len = 0.28;
    const float head = max(max((0.58 - a) / px_a, (a - 0.9) / px_a),
                           (ac - 0.62 * (0.9 - a) / head_len) / px_c);
    return clamp(0.5 - min(shaft, head), 0.0, 1.0);
}

#endif
