#include "tools/app/viewer/style_controls.h"

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace ramus::app::viewer {
namespace {

using Kind = StyleControlKind;
constexpr float kMax = FLT_MAX;
constexpr float kPos = 1e-6f; // style_options.cpp's smallest positive value

StyleControl real(std::string key, float lo, float hi, float slider_lo, float slider_hi,
                  int world = 0) {
    StyleControl c;
    c.key = std::move(key);
    c.kind = Kind::real;
    c.lo = lo;
    c.hi = hi;
    c.slider_lo = slider_lo;
    c.slider_hi = slider_hi;
    c.world = world;
    return c;
}

StyleControl of_kind(std::string key, Kind kind, std::vector<std::string> choices = {}) {
    StyleControl c;
    c.key = std::move(key);
    c.kind = kind;
    c.choices = std::move(choices);
    return c;
}

StyleControl integer(std::string key, float lo, float hi) {
    StyleControl c = real(std::move(key), lo, hi, lo, hi);
    c.kind = Kind::integer;
    return c;
}

// Ranges as set_style_parameter validates them (style_options.cpp); slider ranges are the useful
// part of them (world-unit keys relative to the model's bounding radius).
std::vector<StyleControl> known_controls() {
    return {
        of_kind("style", Kind::styles),
        of_kind("shading", Kind::choice, {"blinn", "none"}),
        of_kind("texture", Kind::text),
        of_kind("scalar", Kind::text),
        of_kind("colour-map", Kind::choice, {"viridis", "inferno", "coolwarm"}),
        of_kind("base-colour", Kind::colour),
        of_kind("background", Kind::colour),
        of_kind("ink", Kind::colour),
        real("ambient", 0.0f, 1.0f, 0.0f, 1.0f),
        real("specular", 0.0f, 10.0f, 0.0f, 2.0f),
        real("u-period", kPos, kMax, 0.01f, 4.0f, 1),
        real("v-period", kPos, kMax, 0.005f, 1.0f, 1),
        real("u-max", kPos, kMax, 0.05f, 10.0f, 1),
        real("v-max", kPos, kMax, 0.005f, 1.0f, 1),
        real("u-spacing", kPos, kMax, 0.005f, 2.0f, 1),
        real("v-spacing", kPos, kMax, 0.002f, 0.5f, 1),
        real("line-width", kPos, 64.0f, 0.25f, 16.0f),
        real("glow-line-spacing", 0.0f, 4096.0f, 0.0f, 64.0f),
        real("hatching-frequency", kPos, 1e30f, 0.5f, 500.0f, -1),
        real("hatching-width", 0.0f, 1.0f, 0.0f, 1.0f),
        real("hatching-length", kPos, kMax, 0.002f, 0.5f, 1),
        real("hatching-falloff", kPos, 64.0f, 0.1f, 16.0f),
        integer("hatching-layers", 1.0f, 8.0f),
        real("hatching-layer-offset", -1e3f, 1e3f, -2.0f, 2.0f),
        real("hatching-tilt", -1e3f, 1e3f, -20.0f, 20.0f),
        integer("hatching-seed", 0.0f, float(1u << 24)),
        real("hatching-length-variation", 0.0f, 1.0f, 0.0f, 1.0f),
        real("hatching-width-variation", 0.0f, 1.0f, 0.0f, 1.0f),
        of_kind("hatching-scalar-variation", Kind::boolean),
        real("hatching-ink", 0.0f, 1.0f, 0.0f, 1.0f),
        real("glow-radius", kPos, 4096.0f, 1.0f, 256.0f),
        real("glow-strength", 0.0f, 1.0f, 0.0f, 1.0f),
        of_kind("glow-colour", Kind::colour),
        real("contour-width", kPos, kMax, 0.25f, 64.0f),
        of_kind("contour-world-width", Kind::boolean),
        of_kind("contour-chroma", Kind::boolean),
        real("contour-near", 0.0f, kMax, 0.0f, 10.0f, 1),
        real("contour-far", 0.0f, kMax, 0.0f, 10.0f, 1),
        of_kind("contour-colour", Kind::colour),
        of_kind("contour-dashed", Kind::boolean),
        real("contour-dash-spacing", kPos, kMax, 0.005f, 2.0f, 1),
        real("contour-dash-duty", kPos, 1.0f, 0.01f, 1.0f),
        of_kind("contour-dash-scalar", Kind::boolean),
        real("contour-dash-scalar-factor", kPos, 1e3f, 0.01f, 10.0f),
        of_kind("contour-arrows", Kind::boolean),
        real("contour-arrow-spacing", kPos, kMax, 0.005f, 2.0f, 1),
        real("contour-extrusion", 0.0f, kMax, 0.0f, 0.05f, 1),
        real("decal-u", kPos, kMax, 0.01f, 4.0f, 1),
        real("decal-v", kPos, kMax, 0.005f, 2.0f, 1),
        of_kind("decal-colour", Kind::colour),
        real("texture-u", kPos, kMax, 0.01f, 4.0f, 1),
        real("texture-v", kPos, kMax, 0.005f, 2.0f, 1),
        real("texture-opacity", 0.0f, 1.0f, 0.0f, 1.0f),
        real("stipple-spacing", kPos, kMax, 0.002f, 0.5f, 1),
        real("stipple-size", kPos, 4.0f, 0.05f, 4.0f),
        real("scalar-min", -kMax, kMax, 0.0f, 0.0f),
        real("scalar-max", -kMax, kMax, 0.0f, 0.0f),
        of_kind("legend", Kind::boolean),
    };
}

std::string json_value_text(const nlohmann::json& value, const std::string& key) {
    // The conversion load_style_file applies (style_options.cpp).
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
                throw std::invalid_argument("'" + key + "' must hold numbers or names");
            }
            text += (text.empty() ? "" : ",") + (x.is_string() ? x.get<std::string>() : x.dump());
        }
        return text;
    }
    throw std::invalid_argument("'" + key + "' has an unsupported value");
}

/// Parses "a,b,c" numbers (for JSON arrays); false when the text is not three numbers.
bool three_numbers(const std::string& text, double out[3]) {
    std::istringstream in(text);
    char comma = 0;
    return (in >> out[0] >> comma) && comma == ',' && (in >> out[1] >> comma) && comma == ',' &&
           (in >> out[2]) && (in >> std::ws).eof();
}

bool one_number(const std::string& text, double& out) {
    std::istringstream in(text);
    return (in >> out) && (in >> std::ws).eof();
}

} // namespace

const std::vector<StyleControl>& style_controls() {
    static const std::vector<StyleControl> controls = [] {
        const std::vector<StyleControl> known = known_controls();
        std::vector<StyleControl> out;
        for (const StyleParameter& p : style_parameters()) {
            const auto it = std::find_if(known.begin(), known.end(),
                                         [&](const StyleControl& c) { return c.key == p.key; });
            out.push_back(it != known.end() ? *it : of_kind(p.key, Kind::text));
        }
        return out;
    }();
    return controls;
}

std::string style_group(const StyleParameter& parameter) {
    std::string word;
    for (char c : parameter.help) {
        if (!std::isalpha(static_cast<unsigned char>(c))) {
            break;
        }
        word += c;
    }
    if (word == "uv" || word == "u" || word == "v") {
        return "uv / u / v";
    }
    const std::vector<std::string>& names = style_names();
    return std::find(names.begin(), names.end(), word) != names.end() ? word : "surface";
}

StyleState::StyleState() : options_(resolve(texts_)) {}

StyleState StyleState::from_flags(const StyleFlags& flags) {
    StyleState state;
    std::map<std::string, std::string> texts;
    if (!flags.style_file.empty()) {
        const std::string where = "style file " + flags.style_file;
        std::ifstream in(flags.style_file, std::ios::binary);
        if (!in) {
            throw std::invalid_argument("cannot read " + where);
        }
        nlohmann::json j;
        try {
            j = nlohmann::json::parse(in);
        } catch (const nlohmann::json::exception& e) {
            throw std::invalid_argument(where + ": invalid JSON (" + std::string(e.what()) + ")");
        }
        if (!j.is_object()) {
            throw std::invalid_argument(where + ": expected a JSON object");
        }
        for (const auto& [key, value] : j.items()) {
            try {
                texts[key] = json_value_text(value, key);
            } catch (const std::invalid_argument& e) {
                throw std::invalid_argument(where + ": " + e.what());
            }
        }
    }
    for (const auto& [key, value] : flags.values) {
        if (!value.empty()) {
            texts[key] = value;
        }
    }
    state.options_ = resolve(texts);
    state.texts_ = std::move(texts);
    return state;
}

StyleOptions StyleState::resolve(const std::map<std::string, std::string>& texts) {
    StyleOptions options;
    // style_parameters() order, as resolve_style_options applies flags; unknown keys throw.
    for (const auto& [key, text] : texts) {
        set_style_parameter(options, key, text);
    }
    validate_style_options(options);
    return options;
}

void StyleState::set(const std::string& key, const std::string& text) {
    std::map<std::string, std::string> texts = texts_;
    texts[key] = text;
    options_ = resolve(texts); // throws before anything changes
    texts_ = std::move(texts);
    ++revision_;
}

void StyleState::reset(const std::string& key) {
    std::map<std::string, std::string> texts = texts_;
    if (texts.erase(key) == 0) {
        return;
    }
    options_ = resolve(texts);
    texts_ = std::move(texts);
    ++revision_;
}

std::string StyleState::text(const std::string& key) const {
    if (const auto it = texts_.find(key); it != texts_.end()) {
        return it->second;
    }
    for (const StyleParameter& p : style_parameters()) {
        if (p.key == key) {
            return p.default_value;
        }
    }
    return {};
}

std::string StyleState::json() const {
    // nlohmann::ordered_json keeps the documented key order.
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    for (const StyleControl& c : style_controls()) {
        const auto it = texts_.find(c.key);
        if (it == texts_.end()) {
            continue;
        }
        const std::string& text = it->second;
        double v[3];
        if (c.kind == Kind::boolean && (text == "true" || text == "false")) {
            j[c.key] = text == "true";
        } else if (c.kind == Kind::colour && three_numbers(text, v)) {
            j[c.key] = {v[0], v[1], v[2]};
        } else if ((c.kind == Kind::real || c.kind == Kind::integer) && one_number(text, v[0])) {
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

void StyleState::save(const std::filesystem::path& path) const {
    std::ofstream out(path, std::ios::binary);
    out << json() << "\n";
    if (!out) {
        throw std::invalid_argument("cannot write " + path.string());
    }
}

} // namespace ramus::app::viewer
