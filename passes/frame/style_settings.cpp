#include "passes/frame/style_settings.h"

#include "engine/core/error.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace ramus::frame {
namespace {

using passes::CompositeParams;

const std::vector<std::pair<std::string, std::uint32_t>>& style_table() {
    static const std::vector<std::pair<std::string, std::uint32_t>> t = {
        {"uv", passes::kStyleUv},
        {"u", passes::kStyleU},
        {"v", passes::kStyleV},
        {"isolines", passes::kStyleIsolines},
        {"hatching", passes::kStyleHatching},
        {"glow", passes::kStyleGlow},
        {"contour", passes::kStyleContour},
        {"decals", passes::kStyleDecals},
        {"texture", passes::kStyleTexture},
        {"stipple", passes::kStyleStipple},
        {"scalar", passes::kStyleScalar},
        {"branches", passes::kStyleBranches}};
    return t;
}

std::string trim(std::string_view s) {
    const auto a = s.find_first_not_of(" \t");
    if (a == std::string_view::npos) {
        return {};
    }
    const auto b = s.find_last_not_of(" \t");
    return std::string(s.substr(a, b - a + 1));
}

[[noreturn]] void bad(std::string_view key, const std::string& what) {
    throw std::invalid_argument("--" + std::string(key) + ": " + what);
}

float parse_float(std::string_view key, std::string_view text) {
    const std::string s = trim(text);
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size() || errno != 0 || !std::isfinite(v) ||
        std::abs(v) > 1e30) {
        bad(key, "'" + s + "' is not a finite number");
    }
    return float(v);
}

std::uint32_t parse_uint(std::string_view key, std::string_view text, std::uint32_t max) {
    const float v = parse_float(key, text);
    if (v < 0.0f || v > float(max) || v != std::floor(v)) {
        bad(key, "'" + trim(text) + "' is not an integer in 0.." + std::to_string(max));
    }
    return std::uint32_t(v);
}

bool parse_bool(std::string_view key, std::string_view text) {
    const std::string s = trim(text);
    if (s == "true" || s == "1" || s == "on" || s == "yes") {
        return true;
    }
    if (s == "false" || s == "0" || s == "off" || s == "no") {
        return false;
    }
    bad(key, "'" + s + "' is not a boolean (true/false)");
}

glm::vec3 parse_colour(std::string_view key, std::string_view text) {
    std::array<float, 3> c{};
    std::size_t start = 0;
    for (int i = 0; i < 3; ++i) {
        const std::size_t comma = text.find(',', start);
        if ((i < 2) != (comma != std::string_view::npos)) {
            bad(key, "a colour is three numbers r,g,b in [0, 1]");
        }
        c[i] = parse_float(key, text.substr(start, comma == std::string_view::npos
                                                       ? std::string_view::npos
                                                       : comma - start));
        if (c[i] < 0.0f || c[i] > 1.0f) {
            bad(key, "colour components must be in [0, 1]");
        }
        start = comma + 1;
    }
    return {c[0], c[1], c[2]};
}

std::string fmt(float v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

std::string fmt(glm::vec3 c) {
    return fmt(c.x) + "," + fmt(c.y) + "," + fmt(c.z);
}

std::string fmt(bool b) {
    return b ? "true" : "false";
}

using OptionalRef = std::optional<float> StyleSettings::*;
using Target = std::function<float&(CompositeParams&)>;

struct Entry {
    StyleParameter doc;
    std::function<void(StyleSettings&, std::string_view)> set;
    OptionalRef automatic = nullptr; ///< keys with an automatic value: where it is held
    Target target = {};              ///< ... and the parameter it resolves into (length keys)
};

// The automatic stroke period (default_hatching_frequency): r̄ / 4 keeps the strokes fixed on
// the mesh while zooming; the pixel bounds keep the two default layers' interleaved strokes
// (half a period apart) resolvable on thin or far vessels and thin in close-ups.
constexpr float kHatchingPeriodRadii = 0.25f;
constexpr float kHatchingPeriodMinPx = 8.0f;
constexpr float kHatchingPeriodMaxPx = 16.0f;

std::string radius_rule(float factor, int power) {
    return power > 0 ? fmt(factor) + " r̄" : fmt(factor) + " / r̄";
}

// Slider ranges: the useful part of the accepted range (world keys in units of the model's
// bounding radius).
struct Slider {
    float lo = 0.0f, hi = 0.0f;
    int world = 0;
};

std::vector<Entry> make_entries() {
    const CompositeParams d;
    std::vector<Entry> e;
    const auto check = [](std::string_view key, float x, float lo, float hi) {
        if (x < lo || x > hi) {
            bad(key, "must be in [" + fmt(lo) + ", " + fmt(hi) + "]");
        }
    };
    auto real = [&](std::string key, float def, std::string help, float lo, float hi, Slider s,
                    std::function<float&(StyleSettings&)> ref) {
        StyleParameter doc{key, StyleKind::real, fmt(def), help, lo, hi, s.lo, s.hi, s.world};
        e.push_back({doc, [key, lo, hi, ref, check](StyleSettings& o, std::string_view v) {
                         const float x = parse_float(key, v);
                         check(key, x, lo, hi);
                         ref(o) = x;
                     }});
    };
    // A real key whose default is decided by the frame.
    auto automatic = [&](std::string key, std::string help, float lo, float hi, Slider s,
                         OptionalRef ref) {
        StyleParameter doc{key, StyleKind::real, "auto", help, lo, hi, s.lo, s.hi, s.world};
        e.push_back({doc,
                     [key, lo, hi, ref, check](StyleSettings& o, std::string_view v) {
                         const float x = parse_float(key, v);
                         check(key, x, lo, hi);
                         o.*ref = x;
                     },
                     ref});
    };
    auto integer = [&](std::string key, std::uint32_t def, std::string help, std::uint32_t lo,
                       std::uint32_t hi, std::function<std::uint32_t&(StyleSettings&)> ref) {
        StyleParameter doc{key,       StyleKind::integer, std::to_string(def), help,
                           float(lo), float(hi),          float(lo),           float(hi)};
        e.push_back({doc, [key, lo, hi, ref](StyleSettings& o, std::string_view v) {
                         const std::uint32_t n = parse_uint(key, v, hi);
                         if (n < lo) {
                             bad(key, "must be " + std::to_string(lo) + ".." + std::to_string(hi));
                         }
                         ref(o) = n;
                     }});
    };
    auto flag = [&](std::string key, bool def, std::string help,
                    std::function<bool&(StyleSettings&)> ref) {
        e.push_back({{key, StyleKind::boolean, fmt(def), help},
                     [key, ref](StyleSettings& o, std::string_view v) {
                         ref(o) = parse_bool(key, v);
                     }});
    };
    auto colour = [&](std::string key, glm::vec3 def, std::string help,
                      std::function<glm::vec3&(StyleSettings&)> ref) {
        e.push_back({{key, StyleKind::colour, fmt(def), help},
                     [key, ref](StyleSettings& o, std::string_view v) {
                         ref(o) = parse_colour(key, v);
                     }});
    };
    // World-unit keys: default radius_factor * r̄^power, resolved into `target`.
    auto length = [&](std::string key, float factor, int power, std::string help, float lo,
                      float hi, Slider s, OptionalRef ref, Target target) {
        StyleParameter doc{key,
                           StyleKind::real,
                           "auto",
                           help + " (auto: " + radius_rule(factor, power) +
                               ", r̄ = the mesh's mean vessel radius 2 |volume| / area)",
                           lo,
                           hi,
                           s.lo,
                           s.hi,
                           s.world,
                           {},
                           factor,
                           power};
        e.push_back({doc,
                     [key, lo, hi, ref, check](StyleSettings& o, std::string_view v) {
                         const float x = parse_float(key, v);
                         check(key, x, lo, hi);
                         o.*ref = x;
                     },
                     ref, target});
    };
    auto choice = [&](std::string key, std::string def, std::string help,
                      std::vector<std::string> names,
                      std::function<void(StyleSettings&, std::size_t)> apply) {
        StyleParameter doc{key, StyleKind::choice, def, help};
        doc.choices = names;
        e.push_back({doc, [key, names, apply](StyleSettings& o, std::string_view v) {
                         const std::string s = trim(v);
                         const auto it = std::find(names.begin(), names.end(), s);
                         if (it == names.end()) {
                             std::string known;
                             for (const std::string& n : names) {
                                 known += (known.empty() ? "" : ", ") + n;
                             }
                             bad(key, "'" + s + "' is not one of " + known);
                         }
                         apply(o, std::size_t(it - names.begin()));
                     }});
    };
    constexpr float inf = std::numeric_limits<float>::max();
    const float pos = 1e-6f;
    e.push_back({{"style", StyleKind::styles, "hatching",
                  "styles to compose: uv,u,v,isolines,hatching,glow,contour,decals,texture,"
                  "stipple,scalar,branches (or shaded)"},
                 [](StyleSettings& o, std::string_view v) {
                     try {
                         o.params.styles = parse_style_list(v);
                     } catch (const std::invalid_argument& err) {
                         bad("style", err.what());
                     }
                 }});
    choice("v-mode", "frame",
           "V per frame from the contours (the paper's) or coherent: carried on the surface "
           "between frames while the camera moves (equal to the per-frame V once it stops; history "
           "dropped on a camera jump)",
           {"frame", "coherent"}, [](StyleSettings& o, std::size_t i) {
               o.v_mode = i == 0 ? VMode::frame : VMode::coherent;
           });
    real("v-blend", 0.05f,
         "coherent V: share of the per-frame V taken each frame the camera moves (1: per frame)",
         1e-3f, 1.0f, {0.01f, 1.0f}, [](StyleSettings& o) -> float& { return o.v_blend; });
    choice("shading", "blinn", "surface shading: blinn (headlight Blinn-Phong) or none",
           {"blinn", "none"}, [](StyleSettings& o, std::size_t i) { o.params.shading = i == 0; });
    e.push_back({{"texture", StyleKind::text, "built-in brick",
                  "RGBA PNG mapped by (U, V) (style texture)"},
                 [](StyleSettings& o, std::string_view v) {
                     o.texture = trim(v);
                 }});
    e.push_back(
        {{"scalar", StyleKind::text, "auto",
          "per-vertex scalar: a vertex field name (e.g. geodesic) or a text file with "
          "one value per vertex; auto: the first extra field other than feature (by name), else U"},
         [](StyleSettings& o, std::string_view v) {
             o.scalar = trim(v);
         }});
    choice("colour-map", "viridis", "colour map of u, v, scalar: viridis, inferno, coolwarm",
           {"viridis", "inferno", "coolwarm"}, [](StyleSettings& o, std::size_t i) {
               o.params.colour_map = passes::ColourMap(std::uint32_t(i));
           });
    colour("base-colour", d.base_colour, "surface albedo (linear RGB)",
           [](StyleSettings& o) -> glm::vec3& { return o.params.base_colour; });
    e.push_back({{"background", StyleKind::colour, fmt(glm::vec3(d.background)),
                  "background colour (linear RGB)"},
                 [](StyleSettings& o, std::string_view v) {
                     const glm::vec3 c = parse_colour("background", v);
                     o.params.background = glm::vec4(c, o.params.background.a);
                 }});
    colour("ink", d.ink, "colour of isolines, hatching strokes and stipple dots",
           [](StyleSettings& o) -> glm::vec3& { return o.params.ink; });
    real("ambient", d.ambient, "ambient term of the shading", 0.0f, 1.0f, {0.0f, 1.0f},
         [](StyleSettings& o) -> float& { return o.params.ambient; });
    real("specular", d.specular, "specular term of the shading", 0.0f, 10.0f, {0.0f, 2.0f},
         [](StyleSettings& o) -> float& { return o.params.specular; });
    length("u-period", 0.75f, 1, "uv: world units of U per colour repeat", pos, inf,
           {0.01f, 4.0f, 1}, &StyleSettings::u_period,
           [](CompositeParams& p) -> float& { return p.u_period; });
    length("v-period", 0.19f, 1, "uv: world units of V per colour repeat", pos, inf,
           {0.005f, 1.0f, 1}, &StyleSettings::v_period,
           [](CompositeParams& p) -> float& { return p.v_period; });
    automatic("u-max", "u: U at the top of the colour map (auto: the mesh's maximum)", pos, inf,
              {0.05f, 10.0f, 1}, &StyleSettings::u_max);
    length("v-max", 1.5f, 1, "v: V at the top of the colour map (V of a tube's centre line = r)",
           pos, inf, {0.005f, 1.0f, 1}, &StyleSettings::v_max,
           [](CompositeParams& p) -> float& { return p.v_max; });
    length("u-spacing", 1.0f, 1, "isolines: world units between U isolines", pos, inf,
           {0.005f, 2.0f, 1}, &StyleSettings::u_spacing,
           [](CompositeParams& p) -> float& { return p.u_spacing; });
    length("v-spacing", 0.5f, 1, "isolines: world units between V isolines", pos, inf,
           {0.002f, 0.5f, 1}, &StyleSettings::v_spacing,
           [](CompositeParams& p) -> float& { return p.v_spacing; });
    real("line-width", d.line_width, "isolines: line width in pixels", pos, 64.0f, {0.25f, 16.0f},
         [](StyleSettings& o) -> float& { return o.params.line_width; });
    real("glow-line-spacing", d.glow_line_spacing,
         "isolines with glow: spacing (pixels) of the background's depth-aware metric; 0 off", 0.0f,
         4096.0f, {0.0f, 64.0f},
         [](StyleSettings& o) -> float& { return o.params.glow_line_spacing; });
    automatic("hatching-frequency",
              "hatching f: strokes per world unit of U (auto: a stroke period of " +
                  fmt(kHatchingPeriodRadii) + " r̄, kept within " + fmt(kHatchingPeriodMinPx) +
                  ".." + fmt(kHatchingPeriodMaxPx) +
                  " pixels at the reference depth; r̄ = the mesh's mean vessel radius "
                  "2 |volume| / area)",
              pos, 1e30f, {0.5f, 500.0f, -1}, &StyleSettings::hatching_frequency);
    real("hatching-width", d.hatching.width,
         "hatching w (Eq. 7; larger: thinner, lighter strokes; a fraction of the stroke period, "
         "so the on-screen width follows hatching-frequency)",
         0.0f, 1.0f, {0.0f, 1.0f},
         [](StyleSettings& o) -> float& { return o.params.hatching.width; });
    // V on a tube's centre line is its radius: at 2.5 r̄ even the shortest strokes
    // (hatching-length-variation 0.6) reach across the visible half of a tube of radius r̄.
    length("hatching-length", 2.5f, 1,
           "hatching l (Eq. 8): stroke length from the contour, world units of V (V = r on the "
           "centre line of a tube of radius r)",
           pos, inf, {0.005f, 2.0f, 1}, &StyleSettings::hatching_length,
           [](CompositeParams& p) -> float& { return p.hatching.length; });
    real("hatching-falloff", d.hatching.falloff, "hatching s (Eq. 8): falloff exponent", pos, 64.0f,
         {0.1f, 16.0f}, [](StyleSettings& o) -> float& { return o.params.hatching.falloff; });
    integer("hatching-layers", d.hatching.layers, "hatching: overlaid stroke layers (1..8)", 1, 8,
            [](StyleSettings& o) -> std::uint32_t& { return o.params.hatching.layers; });
    real("hatching-layer-offset", d.hatching.layer_offset,
         "hatching: offset between layers, in bins", -1e3f, 1e3f, {-2.0f, 2.0f},
         [](StyleSettings& o) -> float& { return o.params.hatching.layer_offset; });
    real("hatching-tilt", d.hatching.tilt,
         "hatching: o = o_k + tilt V (tilted strokes; U offset per unit of V, unitless)", -1e3f,
         1e3f, {-20.0f, 20.0f}, [](StyleSettings& o) -> float& { return o.params.hatching.tilt; });
    integer("hatching-seed", d.hatching.seed,
            "hatching: pseudo-random seed of the per-bin variation", 0, 1u << 24,
            [](StyleSettings& o) -> std::uint32_t& { return o.params.hatching.seed; });
    real("hatching-length-variation", d.hatching.length_variation,
         "hatching a_l: per-bin random length variation", 0.0f, 1.0f, {0.0f, 1.0f},
         [](StyleSettings& o) -> float& { return o.params.hatching.length_variation; });
    real("hatching-width-variation", d.hatching.width_variation,
         "hatching a_w: per-bin random width variation", 0.0f, 1.0f, {0.0f, 1.0f},
         [](StyleSettings& o) -> float& { return o.params.hatching.width_variation; });
    flag("hatching-scalar-variation", d.hatching.scalar_drives_variation,
         "hatching: the scalar scales the variation (Fig. 12)",
         [](StyleSettings& o) -> bool& { return o.params.hatching.scalar_drives_variation; });
    real("hatching-ink", d.hatching.ink,
         "hatching: stroke opacity (1: the displayed colour times the intensity h of Eq. 9)", 0.0f,
         1.0f, {0.0f, 1.0f}, [](StyleSettings& o) -> float& { return o.params.hatching.ink; });
    automatic("glow-radius",
              "glow: radius in pixels of structures at the reference depth (the camera distance); "
              "scales with (reference / depth)^3 (auto: 3.8 r̄ in world units at the reference "
              "depth, at most 0.2 of the image height, "
              "r̄ = the mesh's mean vessel radius 2 |volume| / area)",
              pos, 4096.0f, {1.0f, 256.0f}, &StyleSettings::glow_radius);
    real("glow-strength", d.glow_strength, "glow: opacity", 0.0f, 1.0f, {0.0f, 1.0f},
         [](StyleSettings& o) -> float& { return o.params.glow_strength; });
    colour("glow-colour", d.glow_colour, "glow colour (linear RGB)",
           [](StyleSettings& o) -> glm::vec3& { return o.params.glow_colour; });
    real("contour-width", d.contour.width,
         "contour: margin width from the silhouette inwards (pixels, or world units with "
         "contour-world-width: then the default is 0.15 r̄)",
         pos, inf, {0.25f, 64.0f},
         [](StyleSettings& o) -> float& { return o.params.contour.width; });
    flag("contour-world-width", d.contour.world_width,
         "contour: the margin width is in world units (else pixels)",
         [](StyleSettings& o) -> bool& { return o.params.contour.world_width; });
    flag("contour-chroma", d.contour.chroma_depth,
         "contour: pseudo chroma-depth colours (red near, blue far)",
         [](StyleSettings& o) -> bool& { return o.params.contour.chroma_depth; });
    automatic("contour-near", "contour: depth of red (auto: the model's nearest point)", 0.0f, inf,
              {0.0f, 10.0f, 1}, &StyleSettings::contour_near);
    automatic("contour-far", "contour: depth of blue (auto: the farthest point)", 0.0f, inf,
              {0.0f, 10.0f, 1}, &StyleSettings::contour_far);
    colour("contour-colour", d.contour.colour, "contour: margin colour without chroma-depth",
           [](StyleSettings& o) -> glm::vec3& { return o.params.contour.colour; });
    flag("contour-dashed", d.contour.dashed, "contour: dashes along U",
         [](StyleSettings& o) -> bool& { return o.params.contour.dashed; });
    length("contour-dash-spacing", 0.38f, 1, "contour: world units of U per dash", pos, inf,
           {0.005f, 2.0f, 1}, &StyleSettings::contour_dash_spacing,
           [](CompositeParams& p) -> float& { return p.contour.dash_spacing; });
    real("contour-dash-duty", d.contour.dash_duty, "contour: drawn fraction of each dash period",
         pos, 1.0f, {0.01f, 1.0f},
         [](StyleSettings& o) -> float& { return o.params.contour.dash_duty; });
    flag("contour-dash-scalar", d.contour.dash_follows_scalar,
         "contour: dash spacing follows the scalar (Fig. 15)",
         [](StyleSettings& o) -> bool& { return o.params.contour.dash_follows_scalar; });
    real("contour-dash-scalar-factor", d.contour.dash_scalar_factor,
         "contour: spacing factor at the scalar's maximum", pos, 1e3f, {0.01f, 10.0f},
         [](StyleSettings& o) -> float& { return o.params.contour.dash_scalar_factor; });
    flag("contour-arrows", d.contour.arrows, "contour: arrow decals along grad U in the margin",
         [](StyleSettings& o) -> bool& { return o.params.contour.arrows; });
    length("contour-arrow-spacing", 0.75f, 1, "contour: world units of U per arrow", pos, inf,
           {0.005f, 2.0f, 1}, &StyleSettings::contour_arrow_spacing,
           [](CompositeParams& p) -> float& { return p.contour.arrow_spacing; });
    automatic("contour-extrusion",
              "contour geometry extrusion d (world units; auto: about one pixel)", 0.0f, inf,
              {0.0f, 0.05f, 1}, &StyleSettings::contour_extrusion);
    length("decal-u", 0.75f, 1, "decals: world units of U per arrow", pos, inf, {0.01f, 4.0f, 1},
           &StyleSettings::decal_u, [](CompositeParams& p) -> float& { return p.decal_u; });
    length("decal-v", 0.38f, 1, "decals: world units of V per arrow", pos, inf, {0.005f, 2.0f, 1},
           &StyleSettings::decal_v, [](CompositeParams& p) -> float& { return p.decal_v; });
    colour("decal-colour", d.decal_colour, "decals: arrow colour",
           [](StyleSettings& o) -> glm::vec3& { return o.params.decal_colour; });
    length("texture-u", 0.75f, 1, "texture: world units of U per repeat", pos, inf,
           {0.01f, 4.0f, 1}, &StyleSettings::texture_u,
           [](CompositeParams& p) -> float& { return p.texture_u; });
    length("texture-v", 0.38f, 1, "texture: world units of V per repeat", pos, inf,
           {0.005f, 2.0f, 1}, &StyleSettings::texture_v,
           [](CompositeParams& p) -> float& { return p.texture_v; });
    real("texture-opacity", d.texture_opacity, "texture: opacity over the albedo", 0.0f, 1.0f,
         {0.0f, 1.0f}, [](StyleSettings& o) -> float& { return o.params.texture_opacity; });
    length("stipple-spacing", 0.045f, 1, "stipple: world units between dots", pos, inf,
           {0.002f, 0.5f, 1}, &StyleSettings::stipple_spacing,
           [](CompositeParams& p) -> float& { return p.stipple_spacing; });
    real("stipple-size", d.stipple_size, "stipple: dot size (1: touching at full darkness)", pos,
         4.0f, {0.05f, 4.0f}, [](StyleSettings& o) -> float& { return o.params.stipple_size; });
    automatic("scalar-min", "scalar: value at the bottom of the map (auto: minimum)", -inf, inf, {},
              &StyleSettings::scalar_min);
    automatic("scalar-max", "scalar: value at the top of the map (auto: maximum)", -inf, inf, {},
              &StyleSettings::scalar_max);
    flag("legend", d.legend, "scalar: draw the colour map's legend bar",
         [](StyleSettings& o) -> bool& { return o.params.legend; });
    return e;
}

const std::vector<Entry>& entries() {
    static const std::vector<Entry> e = make_entries();
    return e;
}

} // namespace

const std::vector<std::string>& style_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const auto& [name, bit] : style_table()) {
            n.push_back(name);
        }
        return n;
    }();
    return names;
}

std::uint32_t parse_style_list(std::string_view list) {
    std::uint32_t bits = 0;
    bool any = false;
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t comma = std::min(list.find(',', start), list.size());
        const std::string name = trim(list.substr(start, comma - start));
        start = comma + 1;
        if (name.empty()) {
            continue;
        }
        any = true;
        if (name == "shaded") {
            continue;
        }
        const auto& t = style_table();
        const auto it =
            std::find_if(t.begin(), t.end(), [&](const auto& p) { return p.first == name; });
        if (it == t.end()) {
            std::string known;
            for (const auto& [n, b] : t) {
                known += (known.empty() ? "" : ",") + n;
            }
            throw std::invalid_argument("unknown style '" + name + "' (known: " + known +
                                        ",shaded)");
        }
        bits |= it->second;
    }
    if (!any) {
        throw std::invalid_argument("the style list is empty");
    }
    return bits;
}

std::string style_list_name(std::uint32_t styles) {
    std::string s;
    for (const auto& [name, bit] : style_table()) {
        if (styles & bit) {
            s += (s.empty() ? "" : ",") + name;
        }
    }
    return s.empty() ? "shaded" : s;
}

const std::vector<StyleParameter>& style_parameters() {
    static const std::vector<StyleParameter> docs = [] {
        std::vector<StyleParameter> d;
        for (const Entry& e : entries()) {
            d.push_back(e.doc);
        }
        return d;
    }();
    return docs;
}

void set_style_parameter(StyleSettings& options, std::string_view key, std::string_view value) {
    for (const Entry& e : entries()) {
        if (e.doc.key == key) {
            e.set(options, value);
            options.set_keys.insert(std::string(key));
            return;
        }
    }
    throw std::invalid_argument("unknown style parameter '" + std::string(key) + "'");
}

std::string style_value_text(const nlohmann::json& value, std::string_view key) {
    if (value.is_string()) {
        return value.get<std::string>();
    }
    if (value.is_boolean()) {
        return value.get<bool>() ? "true" : "false";
    }
    if (value.is_number()) {
        return value.dump();
    }
    if (value.is_array()) {
        std::string text;
        for (const auto& x : value) {
            if (!x.is_number() && !x.is_string()) {
                throw std::invalid_argument("'" + std::string(key) +
                                            "' must hold numbers or names");
            }
            text += (text.empty() ? "" : ",") + (x.is_string() ? x.get<std::string>() : x.dump());
        }
        return text;
    }
    throw std::invalid_argument("'" + std::string(key) + "' has an unsupported value");
}

std::vector<std::pair<std::string, std::string>> parse_style_text(std::string_view text,
                                                                  const std::string& where) {
    nlohmann::ordered_json j;
    try {
        j = nlohmann::ordered_json::parse(text.begin(), text.end());
    } catch (const nlohmann::json::exception& e) {
        throw engine::Error(where + ": invalid JSON (" + std::string(e.what()) + ")");
    }
    if (!j.is_object()) {
        throw engine::Error(where + ": expected a JSON object");
    }
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& [key, value] : j.items()) {
        try {
            out.emplace_back(key, style_value_text(nlohmann::json(value), key));
        } catch (const std::invalid_argument& e) {
            throw engine::Error(where + ": " + e.what());
        }
    }
    return out;
}

std::vector<std::pair<std::string, std::string>>
read_style_file(const std::filesystem::path& path) {
    const std::string where = "style file " + path.string();
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw engine::Error("cannot read " + where);
    }
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return parse_style_text(text, where);
}

void load_style_file(const std::filesystem::path& path, StyleSettings& settings) {
    for (const auto& [key, text] : read_style_file(path)) {
        try {
            set_style_parameter(settings, key, text);
        } catch (const std::invalid_argument& e) {
            throw engine::Error("style file " + path.string() + ": " + e.what());
        }
    }
}

std::string style_file_json(const std::map<std::string, std::string>& texts) {
    const auto three_numbers = [](const std::string& text, double out[3]) {
        std::istringstream in(text);
        char comma = 0;
        return (in >> out[0] >> comma) && comma == ',' && (in >> out[1] >> comma) && comma == ',' &&
               (in >> out[2]) && (in >> std::ws).eof();
    };
    const auto one_number = [](const std::string& text, double& out) {
        std::istringstream in(text);
        return (in >> out) && (in >> std::ws).eof();
    };
    // nlohmann::ordered_json keeps the documented key order.
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    for (const StyleParameter& c : style_parameters()) {
        const auto it = texts.find(c.key);
        if (it == texts.end()) {
            continue;
        }
        const std::string& text = it->second;
        double v[3];
        if (c.kind == StyleKind::boolean && (text == "true" || text == "false")) {
            j[c.key] = text == "true";
        } else if (c.kind == StyleKind::colour && three_numbers(text, v)) {
            j[c.key] = {v[0], v[1], v[2]};
        } else if ((c.kind == StyleKind::real || c.kind == StyleKind::integer) &&
                   one_number(text, v[0])) {
            // A JSON number prints the double's shortest round-trip text, which parses to the
            // same float as `text` does; integral values print as integers.
            if (v[0] == std::floor(v[0]) && std::abs(v[0]) < 9e15) {
                j[c.key] = static_cast<long long>(v[0]);
            } else {
                j[c.key] = v[0];
            }
        } else {
            j[c.key] = text; // names, lists, paths, and any other text the key accepts
        }
    }
    return j.dump(2);
}

float style_length(const StyleSettings& settings, std::string_view key, double vessel_radius) {
    if (!(vessel_radius > 0.0) || !std::isfinite(vessel_radius)) {
        throw std::invalid_argument("the mesh's vessel radius must be positive and finite");
    }
    for (const Entry& e : entries()) {
        if (e.doc.key == key && e.doc.radius_factor != 0.0f) {
            const std::optional<float>& given = settings.*e.automatic;
            return given ? *given
                         : float(double(e.doc.radius_factor) *
                                 std::pow(vessel_radius, e.doc.radius_power));
        }
    }
    throw std::invalid_argument("style key '" + std::string(key) + "' has no radius rule");
}

void resolve_lengths(const StyleSettings& settings, double vessel_radius,
                     passes::CompositeParams& params) {
    for (const Entry& e : entries()) {
        if (e.target) {
            e.target(params) = style_length(settings, e.doc.key, vessel_radius);
        }
    }
    if (params.contour.world_width && !settings.is_set("contour-width")) {
        params.contour.width = float(0.15 * vessel_radius);
    }
}

float default_glow_radius_px(double vessel_radius, double pixel_world, std::uint32_t height) {
    const double px = 3.8 * vessel_radius / pixel_world;
    const double hi = std::max(2.0, 0.2 * double(height));
    return float(std::clamp(std::isfinite(px) ? px : hi, 2.0, hi));
}

float default_hatching_frequency(double vessel_radius, double pixel_world) {
    double period = double(kHatchingPeriodRadii) * vessel_radius;
    if (std::isfinite(pixel_world) && pixel_world > 0.0) {
        period = std::clamp(period, double(kHatchingPeriodMinPx) * pixel_world,
                            double(kHatchingPeriodMaxPx) * pixel_world);
    }
    return float(1.0 / period);
}

void validate_style_settings(const StyleSettings& settings) {
    passes::CompositeParams p = settings.params;
    // Automatic values stand in as any valid value (resolve_lengths at r̄ = 1); the contour
    // depths as an ordered pair around the one given, so only a given key's range is checked.
    resolve_lengths(settings, 1.0, p);
    const std::optional<float> near = settings.contour_near, far = settings.contour_far;
    p.contour.near_depth = near ? *near : (far ? 0.5f * *far : 0.0f);
    p.contour.far_depth = far ? *far : p.contour.near_depth + 1.0f;
    p.u_max = settings.u_max.value_or(1.0f);
    p.glow_radius = settings.glow_radius.value_or(p.glow_radius);
    p.hatching.frequency = settings.hatching_frequency.value_or(p.hatching.frequency);
    p.scalar_min = settings.scalar_min.value_or(0.0f);
    p.scalar_max = settings.scalar_max.value_or(p.scalar_min + 1.0f);
    try {
        passes::validate_composite_params(p);
    } catch (const engine::Error& e) {
        throw std::invalid_argument(e.what());
    }
}

StyleSettings make_style_settings(const std::filesystem::path& style_file,
                                  const std::map<std::string, std::string>& values) {
    StyleSettings settings;
    if (!style_file.empty()) {
        load_style_file(style_file, settings);
    }
    for (const StyleParameter& p : style_parameters()) {
        const auto it = values.find(p.key);
        if (it != values.end() && !it->second.empty()) {
            set_style_parameter(settings, p.key, it->second);
        }
    }
    validate_style_settings(settings);
    return settings;
}

} // namespace ramus::frame
