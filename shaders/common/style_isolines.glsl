// Isolines of a scalar with a spacing in its own units and a width in pixels: the distance to
// the nearest multiple of spacing, divided by the scalar's change per pixel, gives the distance
// to the line in pixels (paper Figs. 1, 5, 7, 9). Returns the line's coverage in [0, 1]. Lines
// closer than 3 widths fade out (gone at 1.5 widths) instead of merging into solid ink where the
// scalar changes fast on screen (foreshortening, small images).
#ifndef RAMUS_STYLE_ISOLINES_GLSL
#define RAMUS_STYLE_ISOLINES_GLSL

float style_isoline(float value, float spacing, float change_per_pixel, float width_px) {
    if (!(spacing > 0.0) || !(change_per_pixel > 0.0)) {
        return 0.0;
    }
    const float d = abs(value - spacing * round(value / spacing)) / change_per_pixel;
    const float spacing_px = spacing / change_per_pixel;
    const float fade = clamp(spacing_px / (1.5 * width_px) - 1.0, 0.0, 1.0);
    return clamp(0.5 * width_px + 0.5 - d, 0.0, 1.0) * fade;
}

#endif
