// Dashed contour driven by U (paper 4.4, Fig. 15): the margin is drawn where fract(U / spacing)
// < duty. The spacing may follow a scalar (normalized t in [0, 1]): spacing mix(1, factor, t),
// e.g. denser dashes towards a structure of interest.
#ifndef RAMUS_STYLE_DASHES_GLSL
#define RAMUS_STYLE_DASHES_GLSL

bool style_dash_on(float u, float spacing, float duty) {
    return fract(u / spacing) < duty;
}

#endif
