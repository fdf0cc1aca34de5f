#include "tools/app/viewer/style_panel.h"

#include "engine/core/png_io.h"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace ramus::app::viewer {
namespace {

using Kind = StyleControlKind;

bool parse_number(const std::string& text, float& out) {
    std::istringstream in(text);
    double v = 0.0;
    if (!(in >> v) || !(in >> std::ws).eof() || !std::isfinite(v)) {
        return false;
    }
    out = static_cast<float>(v);
    return true;
}

bool parse_rgb(const std::string& text, float out[3]) {
    std::istringstream in(text);
    char c1 = 0, c2 = 0;
    return (in >> out[0] >> c1 >> out[1] >> c2 >> out[2]) && c1 == ',' && c2 == ',';
}

void tooltip(const StyleParameter& p) {
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("--%s: %s (default %s)", p.key.c_str(), p.help.c_str(),
                          p.default_value.c_str());
    }
}

} // namespace

std::string float_text(float value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.9g", static_cast<double>(value));
    return buffer;
}

bool StylePanel::draw(StyleState& state, float model_radius, std::string& message) {
    bool changed = false;
    // Style toggles first: one checkbox per style bit of the "style" key.
    std::uint32_t bits = state.options().params.styles;
    ImGui::TextUnformatted("styles");
    int column = 0;
    const std::vector<std::string>& names = style_names();
    for (std::size_t i = 0; i < names.size(); ++i) {
        const std::uint32_t bit = parse_style_list(names[i]);
        bool on = (bits & bit) != 0;
        if (column++ % 4 != 0) {
            ImGui::SameLine(static_cast<float>((column - 1) % 4) * 90.0f + 8.0f);
        }
        if (ImGui::Checkbox(names[i].c_str(), &on)) {
            bits = on ? (bits | bit) : (bits & ~bit);
            try {
                state.set("style", style_list_name(bits));
                changed = true;
            } catch (const std::invalid_argument& e) {
                message = e.what();
            }
        }
    }
    if (state.is_set("style")) {
        if (ImGui::SmallButton("reset##style")) {
            state.reset("style");
            changed = true;
        }
        ImGui::SameLine();
    }
    ImGui::Text("--style %s", style_list_name(bits).c_str());

    // Then the keys by group, in the documented order.
    const std::vector<StyleControl>& controls = style_controls();
    const std::vector<StyleParameter>& parameters = style_parameters();
    std::vector<std::string> groups;
    for (const StyleParameter& p : parameters) {
        const std::string g = style_group(p);
        if (std::find(groups.begin(), groups.end(), g) == groups.end()) {
            groups.push_back(g);
        }
    }
    for (const std::string& group : groups) {
        // The groups of the styles shown start open.
        std::uint32_t group_bit = 0;
        try {
            group_bit = group == "surface" || group == "uv / u / v" ? 0 : parse_style_list(group);
        } catch (const std::invalid_argument&) {
        }
        const ImGuiTreeNodeFlags flags =
            group == "surface" || (group_bit & bits) != 0 ? ImGuiTreeNodeFlags_DefaultOpen : 0;
        if (!ImGui::TreeNodeEx(group.c_str(), flags)) {
            continue;
        }
        for (std::size_t i = 0; i < parameters.size() && i < controls.size(); ++i) {
            if (controls[i].kind == Kind::styles || style_group(parameters[i]) != group) {
                continue;
            }
            changed |= draw_control(state, controls[i], parameters[i], model_radius, message);
        }
        ImGui::TreePop();
    }
    return changed;
}

bool StylePanel::draw_control(StyleState& state, const StyleControl& c, const StyleParameter& p,
                              float model_radius, std::string& message) {
    const std::string& key = c.key;
    const std::string text = state.text(key);
    std::string next; // the new text, when the widget changed
    bool commit = false;
    ImGui::PushID(key.c_str());
    ImGui::SetNextItemWidth(150.0f);
    switch (c.kind) {
    case Kind::styles:
        break;
    case Kind::choice: {
        if (ImGui::BeginCombo(key.c_str(), text.c_str())) {
            for (const std::string& choice : c.choices) {
                if (ImGui::Selectable(choice.c_str(), choice == text)) {
                    next = choice;
                    commit = true;
                }
            }
            ImGui::EndCombo();
        }
        break;
    }
    case Kind::boolean: {
        bool on = text == "true" || text == "1" || text == "on" || text == "yes";
        if (ImGui::Checkbox(key.c_str(), &on)) {
            next = on ? "true" : "false";
            commit = true;
        }
        break;
    }
    case Kind::colour: {
        float rgb[3] = {0.0f, 0.0f, 0.0f};
        parse_rgb(text, rgb);
        if (ImGui::ColorEdit3(key.c_str(), rgb, ImGuiColorEditFlags_Float)) {
            for (float& x : rgb) {
                x = std::clamp(x, 0.0f, 1.0f);
            }
            next = float_text(rgb[0]) + "," + float_text(rgb[1]) + "," + float_text(rgb[2]);
            commit = true;
        }
        break;
    }
    case Kind::real:
    case Kind::integer: {
        const float scale = c.world > 0 ? model_radius : c.world < 0 ? 1.0f / model_radius : 1.0f;
        float lo = std::max(c.lo, c.slider_lo * scale), hi = std::min(c.hi, c.slider_hi * scale);
        float value = 0.0f;
        const bool known = parse_number(text, value);
        if (!known) {
            value = c.slider_lo == c.slider_hi ? 0.0f : std::sqrt(std::max(lo, 1e-6f) * hi);
        }
        const char* format = known ? (c.kind == Kind::integer ? "%d" : "%.4g") : "auto";
        if (c.kind == Kind::integer) {
            int v = static_cast<int>(value);
            const bool moved = c.hi - c.lo <= 64.0f
                                   ? ImGui::SliderInt(key.c_str(), &v, int(c.lo), int(c.hi), format)
                                   : ImGui::InputInt(key.c_str(), &v);
            if (moved) {
                next = std::to_string(std::clamp(v, int(c.lo), int(c.hi)));
                commit = true;
            }
        } else if (c.slider_lo == c.slider_hi) {
            const float speed = 0.005f * std::max(std::abs(value), 1.0f);
            if (ImGui::DragFloat(key.c_str(), &value, speed, 0.0f, 0.0f, known ? "%.4g" : "auto")) {
                next = float_text(value);
                commit = true;
            }
        } else {
            const ImGuiSliderFlags flags =
                lo > 0.0f && hi / lo >= 50.0f ? ImGuiSliderFlags_Logarithmic : 0;
            if (ImGui::SliderFloat(key.c_str(), &value, lo, hi, format, flags)) {
                next = float_text(value);
                commit = true;
            }
        }
        break;
    }
    case Kind::text: {
        auto it = edits_.find(key);
        if (it == edits_.end()) {
            it = edits_.emplace(key, state.is_set(key) ? text : std::string()).first;
        }
        std::array<char, 512> buffer{};
        std::strncpy(buffer.data(), it->second.c_str(), buffer.size() - 1);
        if (ImGui::InputTextWithHint(key.c_str(), p.default_value.c_str(), buffer.data(),
                                     buffer.size(), ImGuiInputTextFlags_EnterReturnsTrue)) {
            next = buffer.data();
            commit = true;
        }
        it->second = buffer.data();
        break;
    }
    }
    tooltip(p);
    bool changed = false;
    if (commit) {
        try {
            if (key == "texture" && !next.empty()) {
                // Checked here: a bad texture would otherwise fail the frame.
                (void)engine::read_png_rgba(next);
            }
            if (c.kind == Kind::text && next.empty()) {
                state.reset(key);
            } else {
                state.set(key, next);
            }
            changed = true;
            message.clear();
        } catch (const std::exception& e) {
            message = e.what();
        }
    }
    if (state.is_set(key)) {
        ImGui::SameLine();
        if (ImGui::SmallButton("reset")) {
            state.reset(key);
            edits_.erase(key);
            changed = true;
        }
    }
    ImGui::PopID();
    return changed;
}

} // namespace ramus::app::viewer
