// The flag values of the composite's style shape (its specialization constants), shared by C++
// (passes/composite_pass.h) and GLSL (composite.comp, common/style_colour_maps.glsl via
// GL_GOOGLE_include_directive), so the packing and the shader cannot drift apart. Only #define
// lines of unsigned literals and comments: valid in both languages.
#ifndef RAMUS_STYLE_BITS_H
#define RAMUS_STYLE_BITS_H

// Styles (CompositeParams::styles, kStyles), combined with |.
#define RAMUS_STYLE_UV (1u << 0)
#define RAMUS_STYLE_U (1u << 1)
#define RAMUS_STYLE_V (1u << 2)
#define RAMUS_STYLE_ISOLINES (1u << 3)
#define RAMUS_STYLE_HATCHING (1u << 4)
#define RAMUS_STYLE_GLOW (1u << 5)
#define RAMUS_STYLE_CONTOUR (1u << 6)
#define RAMUS_STYLE_DECALS (1u << 7)
#define RAMUS_STYLE_TEXTURE (1u << 8)
#define RAMUS_STYLE_STIPPLE (1u << 9)
#define RAMUS_STYLE_SCALAR (1u << 10)
#define RAMUS_STYLE_BRANCHES (1u << 11)
#define RAMUS_STYLE_ALL ((1u << 12) - 1u)

// Contour margin options (ContourStyle, kContourFlags).
#define RAMUS_CONTOUR_CHROMA (1u << 0)
#define RAMUS_CONTOUR_DASHES (1u << 1)
#define RAMUS_CONTOUR_ARROWS (1u << 2)
#define RAMUS_CONTOUR_WORLD (1u << 3)
#define RAMUS_CONTOUR_DASH_SCALAR (1u << 4)

// Colour map ids (passes::ColourMap, kColourMap).
#define RAMUS_COLOUR_MAP_VIRIDIS 0u
#define RAMUS_COLOUR_MAP_INFERNO 1u
#define RAMUS_COLOUR_MAP_COOLWARM 2u

#endif
