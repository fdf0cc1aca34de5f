#include "tools/app/style_options.h"

#include "engine/core/error.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace ramus::app {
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
        {"scalar", passes::kStyleScalar}};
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

struct Entry {
    StyleParameter doc;
    std::function<void(StyleOptions&, std::string_view)> set;
    std::function<float&(StyleOptions&)> ref = {}; ///< world-unit keys: the value
};

std::string radius_rule(float factor, int power) {
    return power > 0 ? fmt(factor) + " r̄" : fmt(factor) + " / r̄";
}

std::vector<Entry> make_entries() {
    const CompositeParams d;
    std::vector<Entry> e;
    auto real = [&e](std::string key, float def, std::string help, float lo, float hi,
                     std::function<float&(StyleOptions&)> ref, bool auto_default = false) {
        e.push_back({{key, auto_default ? "auto" : fmt(def), help},
                     [key, lo, hi, ref](StyleOptions& o, std::string_view v) {
                         const float x = parse_float(key, v);
                         if (x < lo || x > hi) {
                             bad(key, "must be in [" + fmt(lo) + ", " + fmt(hi) + "]");
                         }
                         ref(o) = x;
                     }});
    };
    auto flag = [&e](std::string key, bool def, std::string help,
                     std::function<bool&(StyleOptions&)> ref) {
        e.push_back({{key, fmt(def), help}, [key, ref](StyleOptions& o, std::string_view v) {
                         ref(o) = parse_bool(key, v);
                     }});
    };
    auto colour = [&e](std::string key, glm::vec3 def, std::string help,
                       std::function<glm::vec3&(StyleOptions&)> ref) {
        e.push_back({{key, fmt(def), help}, [key, ref](StyleOptions& o, std::string_view v) {
                         ref(o) = parse_colour(key, v);
                     }});
    };
    // World-unit keys: default radius_factor * r̄^power (apply_length_defaults).
    auto length = [&e](std::string key, float factor, int power, std::string help, float lo,
                       float hi, std::function<float&(StyleOptions&)> ref) {
        StyleParameter doc{key, "auto",
                           help + " (auto: " + radius_rule(factor, power) +
                               ", r̄ = the mesh's mean vessel radius 2 |volume| / area)",
                           factor, power};
        e.push_back({doc,
                     [key, lo, hi, ref](StyleOptions& o, std::string_view v) {
                         const float x = parse_float(key, v);
                         if (x < lo || x > hi) {
                             bad(key, "must be in [" + fmt(lo) + ", " + fmt(hi) + "]");
                         }
                         ref(o) = x;
                     },
                     ref});
    };
    constexpr float inf = std::numeric_limits<float>::max();
    const float pos = 1e-6f;
    e.push_back({{"style", "hatching",
                  "styles to compose: uv,u,v,isolines,hatching,glow,contour,decals,texture,"
                  "stipple,scalar (or shaded)"},
                 [](StyleOptions& o, std::string_view v) {
                     try {
                         o.params.styles = parse_style_list(v);
                     } catch (const std::invalid_argument& err) {
                         bad("style", err.what());
                     }
                 }});
    e.push_back({{"shading", "blinn", "surface shading: blinn (headlight Blinn-Phong) or none"},
                 [](StyleOptions& o, std::string_view v) {
                     const std::string s = trim(v);
                     if (s != "blinn" && s != "none") {
                         bad("shading", "'" + s + "' is not blinn or none");
                     }
                     o.params.shading = s == "blinn";
                 }});
    e.push_back({{"texture", "built-in brick", "RGBA PNG mapped by (U, V) (style texture)"},
                 [](StyleOptions& o, std::string_view v) {
                     o.texture = trim(v);
                 }});
    e.push_back(
        {{"scalar", "auto",
          "per-vertex scalar: a vertex field name (e.g. geodesic) or a text file with "
          "one value per vertex; auto: the first extra field other than feature (by name), else U"},
         [](StyleOptions& o, std::string_view v) {
             o.scalar = trim(v);
         }});
    e.push_back(
        {{"colour-map", "viridis", "colour map of u, v, scalar: viridis, inferno, coolwarm"},
         [](StyleOptions& o, std::string_view v) {
             const std::string s = trim(v);
             if (s == "viridis") {
                 o.params.colour_map = passes::ColourMap::Viridis;
             } else if (s == "inferno") {
                 o.params.colour_map = passes::ColourMap::Inferno;
             } else if (s == "coolwarm") {
                 o.params.colour_map = passes::ColourMap::Coolwarm;
             } else {
                 bad("colour-map", "'" + s + "' is not viridis, inferno or coolwarm");
             }
         }});
    colour("base-colour", d.base_colour, "surface albedo (linear RGB)",
           [](StyleOptions& o) -> glm::vec3& { return o.params.base_colour; });
    e.push_back({{"background", fmt(glm::vec3(d.background)), "background colour (linear RGB)"},
                 [](StyleOptions& o, std::string_view v) {
                     const glm::vec3 c = parse_colour("background", v);
                     o.params.background = glm::vec4(c, o.params.background.a);
                 }});
    colour("ink", d.ink, "colour of isolines, hatching strokes and stipple dots",
           [](StyleOptions& o) -> glm::vec3& { return o.params.ink; });
    real("ambient", d.ambient, "ambient term of the shading", 0.0f, 1.0f,
         [](StyleOptions& o) -> float& { return o.params.ambient; });
    real("specular", d.specular, "specular term of the shading", 0.0f, 10.0f,
         [](StyleOptions& o) -> float& { return o.params.specular; });
    length("u-period", 0.75f, 1, "uv: world units of U per colour repeat", pos, inf,
           [](StyleOptions& o) -> float& { return o.params.u_period; });
    length("v-period", 0.19f, 1, "uv: world units of V per colour repeat", pos, inf,
           [](StyleOptions& o) -> float& { return o.params.v_period; });
    real(
        "u-max", d.u_max, "u: U at the top of the colour map (auto: the mesh's maximum)", pos, inf,
        [](StyleOptions& o) -> float& { return o.params.u_max; }, true);
    length("v-max", 1.5f, 1, "v: V at the top of the colour map (V of a tube's centre line = r)",
           pos, inf, [](StyleOptions& o) -> float& { return o.params.v_max; });
    length("u-spacing", 1.0f, 1, "isolines: world units between U isolines", pos, inf,
           [](StyleOptions& o) -> float& { return o.params.u_spacing; });
    length("v-spacing", 0.5f, 1, "isolines: world units between V isolines", pos, inf,
           [](StyleOptions& o) -> float& { return o.params.v_spacing; });
    real("line-width", d.line_width, "isolines: line width in pixels", pos, 64.0f,
         [](StyleOptions& o) -> float& { return o.params.line_width; });
    real("glow-line-spacing", d.glow_line_spacing,
         "isolines with glow: spacing (pixels) of the background's depth-aware metric; 0 off", 0.0f,
         4096.0f, [](StyleOptions& o) -> float& { return o.params.glow_line_spacing; });
    length("hatching-frequency", 5.3f, -1, "hatching f: strokes per world unit of U", pos, 1e30f,
           [](StyleOptions& o) -> float& { return o.params.hatching.frequency; });
    real("hatching-width", d.hatching.width, "hatching w (Eq. 7; larger: thinner strokes)", 0.0f,
         1.0f, [](StyleOptions& o) -> float& { return o.params.hatching.width; });
    length("hatching-length", 0.45f, 1,
           "hatching l (Eq. 8): stroke length from the contour, world units of V", pos, inf,
           [](StyleOptions& o) -> float& { return o.params.hatching.length; });
    real("hatching-falloff", d.hatching.falloff, "hatching s (Eq. 8): falloff exponent", pos, 64.0f,
         [](StyleOptions& o) -> float& { return o.params.hatching.falloff; });
    e.push_back({{"hatching-layers", std::to_string(d.hatching.layers),
                  "hatching: overlaid stroke layers (1..8)"},
                 [](StyleOptions& o, std::string_view v) {
                     const std::uint32_t n = parse_uint("hatching-layers", v, 8);
                     if (n == 0) {
                         bad("hatching-layers", "must be 1..8");
                     }
                     o.params.hatching.layers = n;
                 }});
    real("hatching-layer-offset", d.hatching.layer_offset,
         "hatching: offset between layers, in bins", -1e3f, 1e3f,
         [](StyleOptions& o) -> float& { return o.params.hatching.layer_offset; });
    real("hatching-tilt", d.hatching.tilt,
         "hatching: o = o_k + tilt V (tilted strokes; U offset per unit of V, unitless)", -1e3f,
         1e3f, [](StyleOptions& o) -> float& { return o.params.hatching.tilt; });
    e.push_back({{"hatching-seed", std::to_string(d.hatching.seed),
                  "hatching: pseudo-random seed of the per-bin variation"},
                 [](StyleOptions& o, std::string_view v) {
                     o.params.hatching.seed = parse_uint("hatching-seed", v, 1u << 24);
                 }});
    real("hatching-length-variation", d.hatching.length_variation,
         "hatching a_l: per-bin random length variation", 0.0f, 1.0f,
         [](StyleOptions& o) -> float& { return o.params.hatching.length_variation; });
    real("hatching-width-variation", d.hatching.width_variation,
         "hatching a_w: per-bin random width variation", 0.0f, 1.0f,
         [](StyleOptions& o) -> float& { return o.params.hatching.width_variation; });
    flag("hatching-scalar-variation", d.hatching.scalar_drives_variation,
         "hatching: the scalar scales the variation (Fig. 12)",
         [](StyleOptions& o) -> bool& { return o.params.hatching.scalar_drives_variation; });
    real("hatching-ink", d.hatching.ink, "hatching: stroke opacity", 0.0f, 1.0f,
         [](StyleOptions& o) -> float& { return o.params.hatching.ink; });
    real(
        "glow-radius", d.glow_radius,
        "glow: radius in pixels of structures at the reference depth (the camera distance); "
        "scales with (reference / depth)^3 (auto: 3.8 r̄ in world units at the reference depth, at "
        "most 0.2 of the image height, "
        "r̄ = the mesh's mean vessel radius 2 |volume| / area)",
        pos, 4096.0f, [](StyleOptions& o) -> float& { return o.params.glow_radius; }, true);
    real("glow-strength", d.glow_strength, "glow: opacity", 0.0f, 1.0f,
         [](StyleOptions& o) -> float& { return o.params.glow_strength; });
    colour("glow-colour", d.glow_colour, "glow colour (linear RGB)",
           [](StyleOptions& o) -> glm::vec3& { return o.params.glow_colour; });
    real("contour-width", d.contour.width,
         "contour: margin width from the silhouette inwards (pixels, or world units with "
         "contour-world-width: then the default is 0.15 r̄)",
         pos, inf, [](StyleOptions& o) -> float& { return o.params.contour.width; });
    flag("contour-world-width", d.contour.world_width,
         "contour: the margin width is in world units (else pixels)",
         [](StyleOptions& o) -> bool& { return o.params.contour.world_width; });
    flag("contour-chroma", d.contour.chroma_depth,
         "contour: pseudo chroma-depth colours (red near, blue far)",
         [](StyleOptions& o) -> bool& { return o.params.contour.chroma_depth; });
    real(
        "contour-near", d.contour.near_depth,
        "contour: depth of red (auto: the model's nearest point)", 0.0f, inf,
        [](StyleOptions& o) -> float& { return o.params.contour.near_depth; }, true);
    real(
        "contour-far", d.contour.far_depth, "contour: depth of blue (auto: the farthest point)",
        0.0f, inf, [](StyleOptions& o) -> float& { return o.params.contour.far_depth; }, true);
    colour("contour-colour", d.contour.colour, "contour: margin colour without chroma-depth",
           [](StyleOptions& o) -> glm::vec3& { return o.params.contour.colour; });
    flag("contour-dashed", d.contour.dashed, "contour: dashes along U",
         [](StyleOptions& o) -> bool& { return o.params.contour.dashed; });
    length("contour-dash-spacing", 0.38f, 1, "contour: world units of U per dash", pos, inf,
           [](StyleOptions& o) -> float& { return o.params.contour.dash_spacing; });
    real("contour-dash-duty", d.contour.dash_duty, "contour: drawn fraction of each dash period",
         pos, 1.0f, [](StyleOptions& o) -> float& { return o.params.contour.dash_duty; });
    flag("contour-dash-scalar", d.contour.dash_follows_scalar,
         "contour: dash spacing follows the scalar (Fig. 15)",
         [](StyleOptions& o) -> bool& { return o.params.contour.dash_follows_scalar; });
    real("contour-dash-scalar-factor", d.contour.dash_scalar_factor,
         "contour: spacing factor at the scalar's maximum", pos, 1e3f,
         [](StyleOptions& o) -> float& { return o.params.contour.dash_scalar_factor; });
    flag("contour-arrows", d.contour.arrows, "contour: arrow decals along grad U in the margin",
         [](StyleOptions& o) -> bool& { return o.params.contour.arrows; });
    length("contour-arrow-spacing", 0.75f, 1, "contour: world units of U per arrow", pos, inf,
           [](StyleOptions& o) -> float& { return o.params.contour.arrow_spacing; });
    real(
        "contour-extrusion", 0.0f,
        "contour geometry extrusion d (world units; auto: about one pixel)", 0.0f, inf,
        [](StyleOptions& o) -> float& { return o.contour_extrusion; }, true);
    length("decal-u", 0.75f, 1, "decals: world units of U per arrow", pos, inf,
           [](StyleOptions& o) -> float& { return o.params.decal_u; });
    length("decal-v", 0.38f, 1, "decals: world units of V per arrow", pos, inf,
           [](StyleOptions& o) -> float& { return o.params.decal_v; });
    colour("decal-colour", d.decal_colour, "decals: arrow colour",
           [](StyleOptions& o) -> glm::vec3& { return o.params.decal_colour; });
    length("texture-u", 0.75f, 1, "texture: world units of U per repeat", pos, inf,
           [](StyleOptions& o) -> float& { return o.params.texture_u; });
    length("texture-v", 0.38f, 1, "texture: world units of V per repeat", pos, inf,
           [](StyleOptions& o) -> float& { return o.params.texture_v; });
    real("texture-opacity", d.texture_opacity, "texture: opacity over the albedo", 0.0f, 1.0f,
         [](StyleOptions& o) -> float& { return o.params.texture_opacity; });
    length("stipple-spacing", 0.045f, 1, "stipple: world units between dots", pos, inf,
           [](StyleOptions& o) -> float& { return o.params.stipple_spacing; });
    real("stipple-size", d.stipple_size, "stipple: dot size (1: touching at full darkness)", pos,
         4.0f, [](StyleOptions& o) -> float& { return o.params.stipple_size; });
    real(
        "scalar-min", d.scalar_min, "scalar: value at the bottom of the map (auto: minimum)", -inf,
        inf, [](StyleOptions& o) -> float& { return o.params.scalar_min; }, true);
    real(
        "scalar-max", d.scalar_max, "scalar: value at the top of the map (auto: maximum)", -inf,
        inf, [](StyleOptions& o) -> float& { return o.params.scalar_max; }, true);
    flag("legend", d.legend, "scalar: draw the colour map's legend bar",
         [](StyleOptions& o) -> bool& { return o.params.legend; });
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

void set_style_parameter(StyleOptions& options, std::string_view key, std::string_view value) {
    for (const Entry& e : entries()) {
        if (e.doc.key == key) {
            e.set(options, value);
            options.set_keys.insert(std::string(key));
            return;
        }
    }
    throw std::invalid_argument("unknown style parameter '" + std::string(key) + "'");
}

void load_style_file(const std::filesystem::path& path, StyleOptions& options) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw std::invalid_argument("cannot read style file " + path.string());
    }
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw std::invalid_argument("style file " + path.string() + ": invalid JSON (" +
                                    std::string(e.what()) + ")");
    }
    if (!j.is_object()) {
        throw std::invalid_argument("style file " + path.string() + ": expected a JSON object");
    }
    for (const auto& [key, value] : j.items()) {
        std::string text;
        if (value.is_string()) {
            text = value.get<std::string>();
        } else if (value.is_boolean()) {
            text = value.get<bool>() ? "true" : "false";
        } else if (value.is_number()) {
            text = value.dump();
        } else if (value.is_array()) {
            for (const auto& x : value) {
                if (!x.is_number() && !x.is_string()) {
                    throw std::invalid_argument("style file " + path.string() + ": '" + key +
                                                "' must hold numbers or names");
                }
                text +=
                    (text.empty() ? "" : ",") + (x.is_string() ? x.get<std::string>() : x.dump());
            }
        } else {
            throw std::invalid_argument("style file " + path.string() + ": '" + key +
                                        "' has an unsupported value");
        }
        try {
            set_style_parameter(options, key, text);
        } catch (const std::invalid_argument& e) {
            throw std::invalid_argument("style file " + path.string() + ": " + e.what());
        }
    }
}

void apply_length_defaults(StyleOptions& options, double vessel_radius) {
    if (!(vessel_radius > 0.0) || !std::isfinite(vessel_radius)) {
        throw std::invalid_argument("the mesh's vessel radius must be positive and finite");
    }
    for (const Entry& e : entries()) {
        if (e.doc.radius_factor == 0.0f || options.is_set(e.doc.key)) {
            continue;
        }
        e.ref(options) =
            float(double(e.doc.radius_factor) * std::pow(vessel_radius, e.doc.radius_power));
    }
    if (options.params.contour.world_width && !options.is_set("contour-width")) {
        options.params.contour.width = float(0.15 * vessel_radius);
    }
}

float default_glow_radius_px(double vessel_radius, double pixel_world, std::uint32_t height) {
    const double px = 3.8 * vessel_radius / pixel_world;
    const double hi = std::max(2.0, 0.2 * double(height));
    return float(std::clamp(std::isfinite(px) ? px : hi, 2.0, hi));
}

void validate_style_options(const StyleOptions& options) {
    passes::CompositeParams p = options.params;
    // Auto keys are filled by the frame; validate them only when given.
    // With one of the pair given, the other is auto: stand in a value that orders after
    // (or before) the given one, so only the given key's own range is checked.
    const bool near_set = options.is_set("contour-near"), far_set = options.is_set("contour-far");
    if (!near_set && !far_set) {
        p.contour.near_depth = 0.0f;
        p.contour.far_depth = 1.0f;
    } else if (near_set && !far_set) {
        p.contour.far_depth = p.contour.near_depth + 1.0f;
    } else if (far_set && !near_set) {
        p.contour.near_depth = 0.5f * p.contour.far_depth;
    }
    try {
        passes::validate_composite_params(p);
    } catch (const engine::Error& e) {
        throw std::invalid_argument(e.what());
    }
}

const std::vector<StylePreset>& demo_gallery() {
    static const std::vector<StylePreset> g = {
        {"uv", "style=uv", "Fig. 7"},
        {"u", "style=u", "Fig. 1"},
        {"v", "style=v", "Fig. 5"},
        {"isolines", "style=isolines", "Figs. 1, 7"},
        {"hatching", "style=hatching", "Fig. 11 (right)"},
        {"glow", "style=glow,isolines;glow-line-spacing=6", "Fig. 9"},
        {"contour", "style=contour", "Fig. 16"},
        {"contour_dashed",
         "style=contour;contour-dashed=true;contour-chroma=false;contour-dash-scalar=true",
         "Fig. 15"},
        {"contour_arrows",
         "style=contour;contour-arrows=true;contour-width=14;contour-chroma=false;"
         "contour-colour=0.1,0.1,0.45",
         "Fig. 14 (top)"},
        {"decals", "style=decals", "Fig. 14 (bottom)"},
        {"texture", "style=texture", "Fig. 23"},
        {"stipple", "style=stipple", "Fig. 21"},
        {"scalar", "style=scalar", "Fig. 17 (colour map only)"},
        {"hatching_scalar", "style=hatching;hatching-scalar-variation=true", "Fig. 12"},
        {"fig10_glow_hatching",
         "style=glow,hatching;base-colour=0.85,0.85,0.85;glow-colour=0.9,0.55,0.1", "Fig. 10"},
        {"fig17_scalar_chroma_hatching", "style=scalar,contour,hatching;hatching-ink=0.6",
         "Fig. 17"},
    };
    return g;
}

StyleOptions preset_style_options(const StylePreset& preset, std::uint32_t height) {
    StyleOptions o;
    const std::string& spec = preset.spec;
    std::size_t start = 0;
    while (start < spec.size()) {
        const std::size_t end = std::min(spec.find(';', start), spec.size());
        const std::string kv = spec.substr(start, end - start);
        const std::size_t eq = kv.find('=');
        if (eq == std::string::npos) {
            throw std::invalid_argument("style preset " + preset.name + ": '" + kv +
                                        "' is not key=value");
        }
        set_style_parameter(o, kv.substr(0, eq), kv.substr(eq + 1));
        start = end + 1;
    }
    // Pixel sizes (contour width, line width, glow-line spacing) are tuned for 480 rows; keep the
    // look at other sizes. World lengths and the
    // glow radius follow the mesh (apply_length_defaults, default_glow_radius_px).
    const float k = std::max(1.0f, float(height) / 480.0f);
    if (!o.params.contour.world_width) {
        o.params.contour.width *= k;
    }
    o.params.line_width *= k;
    o.params.glow_line_spacing *= k;
    validate_style_options(o);
    return o;
}

void add_style_flags(CLI::App& command, StyleFlags& flags) {
    command.add_option("--style-file", flags.style_file,
                       "JSON object of style parameters (keys as the flags below, without --)");
    for (const StyleParameter& p : style_parameters()) {
        command.add_option("--" + p.key, flags.values[p.key],
                           p.help + " (default " + p.default_value + ")");
    }
}

StyleOptions resolve_style_options(const StyleFlags& flags) {
    StyleOptions options;
    if (!flags.style_file.empty()) {
        load_style_file(flags.style_file, options);
    }
    for (const StyleParameter& p : style_parameters()) {
        const auto it = flags.values.find(p.key);
        if (it != flags.values.end() && !it->second.empty()) {
            set_style_parameter(options, p.key, it->second);
        }
    }
    validate_style_options(options);
    return options;
}

} // namespace ramus::app
