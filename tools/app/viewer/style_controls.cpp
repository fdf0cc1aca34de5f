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

const std::vector<StyleControl>& style_controls() {
    return frame::style_parameters();
}

std::string style_group(const StyleControl& parameter) {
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
    const std::vector<std::string>& names = frame::style_names();
    return std::find(names.begin(), names.end(), word) != names.end() ? word : "surface";
}

StyleState::StyleState() : options_(resolve(texts_)) {}

StyleState StyleState::from_flags(const StyleFlags& flags) {
    StyleState state;
    std::map<std::string, std::string> texts;
    if (!flags.style_file.empty()) {
        for (const auto& [key, text] : frame::read_style_file(flags.style_file)) {
            texts[key] = text;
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

frame::StyleSettings StyleState::resolve(const std::map<std::string, std::string>& texts) {
    frame::StyleSettings options;
    // style_parameters() order, as resolve_style_options applies flags; unknown keys throw.
    for (const auto& [key, text] : texts) {
        frame::set_style_parameter(options, key, text);
    }
    frame::validate_style_settings(options);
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
    for (const StyleControl& p : style_controls()) {
        if (p.key == key) {
            return p.default_value;
        }
    }
    return {};
}

std::string StyleState::json() const {
    return frame::style_file_json(texts_);
}

void StyleState::save(const std::filesystem::path& path) const {
    std::ofstream out(path, std::ios::binary);
    out << json() << "\n";
    if (!out) {
        throw std::invalid_argument("cannot write " + path.string());
    }
}

} // namespace ramus::app::viewer
