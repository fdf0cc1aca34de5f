// Isolines of a scalar with a spacing in its own units and a width in pixels: the distance to
// the nearest multiple of spacing, divided by the scalar's change per pixel, gives the distance
// to the line in pixels (paper Figs. 1, 5, 7, 9). Returns the line's coverage in [0, 1].
#ifndef RAMUS_STYLE_ISOLINES_GLSL
#define RAMUS_STYLE_ISOLINES_GLSL

float style_isoline(float value, float spacing, float change_per_pixel, float width_px) {
    if (!(spacing > 0.0) || !(change_per_pixel > 0.0)) {
        return 0.0;
    }
    const float d = abs(value - spacing * round(value / spacing)) / change_per_pixel;
    return clamp(0.5 * width_px + 0.5 - d, 0.0, 1.0);
}

#endif
