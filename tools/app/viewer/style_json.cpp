#include "tools/app/viewer/viewer_app.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace ramus::app::viewer {

std::string shade_style_json(const passes::ShadeParams& s) {
    nlohmann::json j;
    j["base_colour"] = {s.base_colour.x, s.base_colour.y, s.base_colour.z};
    j["background"] = {s.background.x, s.background.y, s.background.z, s.background.w};
    j["ambient"] = s.ambient;
    j["specular"] = s.specular;
    j["colour_by_attribute"] = s.colour_by_attribute;
    return j.dump(2);
}

passes::ShadeParams parse_shade_style_json(const std::string& text,
                                           const passes::ShadeParams& base) {
    passes::ShadeParams s = base;
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw std::invalid_argument(std::string("style JSON: ") + e.what());
    }
    if (!j.is_object()) {
        throw std::invalid_argument("style JSON must be an object");
    }
    const auto unit = [](const nlohmann::json& v, const char* key) {
        if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < 0.0 ||
            v.get<double>() > 1.0) {
            throw std::invalid_argument(std::string("style JSON: '") + key +
                                        "' must hold numbers within 0..1");
        }
        return v.get<float>();
    };
    const auto colour = [&](const char* key, float* out, std::size_t n) {
        if (!j.contains(key))
            return;
        const nlohmann::json& v = j[key];
        if (!v.is_array() || v.size() != n) {
            throw std::invalid_argument(std::string("style JSON: '") + key + "' must be " +
                                        std::to_string(n) + " numbers");
        }
        for (std::size_t i = 0; i < n; ++i)
            out[i] = unit(v[i], key);
    };
    colour("base_colour", &s.base_colour.x, 3);
    colour("background", &s.background.x, 4);
    if (j.contains("ambient"))
        s.ambient = unit(j["ambient"], "ambient");
    if (j.contains("specular"))
        s.specular = unit(j["specular"], "specular");
    if (j.contains("colour_by_attribute")) {
        if (!j["colour_by_attribute"].is_boolean()) {
            throw std::invalid_argument("style JSON: 'colour_by_attribute' must be true or false");
        }
        s.colour_by_attribute = j["colour_by_attribute"].get<bool>();
    }
    return s;
}

} // namespace ramus::app::viewer
