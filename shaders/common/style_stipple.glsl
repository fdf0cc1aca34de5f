// Stippling in (U, V) (paper Fig. 21): one dot per cell of a grid with the given spacing (world
// units), jittered by a hash of the cell, with a radius that grows with the darkness of the
// shaded colour (area ~ darkness). Returns the ink coverage in [0, 1].
#ifndef RAMUS_STYLE_STIPPLE_GLSL
#define RAMUS_STYLE_STIPPLE_GLSL
#include "common/style_hash.glsl"

float style_stipple(vec2 uv, float spacing, float darkness, float size, float px_per_cell) {
    const vec2 g = uv / spacing;
    const vec2 cell = floor(g);
    const int key = int(cell.x) * 73856093 ^ int(cell.y) * 19349663;
    const vec2 jitter = vec2(style_hash01(key, 11u, 1u), style_hash01(key, 11u, 2u)) - 0.5;
    const vec2 centre = cell + 0.5 + 0.35 * jitter;
    const float r = size * 0.45 * sqrt(clamp(darkness, 0.0, 1.0));
    const float d_px = (length(g - centre) - r) * px_per_cell;
    return r > 0.0 ? clamp(0.5 - d_px, 0.0, 1.0) : 0.0;
}

#endif
