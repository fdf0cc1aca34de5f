#pragma once
// Dear ImGui controls for every style key (tools/app/viewer/style_controls.h): toggles for the
// styles, a combo per name list, checkboxes, colour pickers, sliders in the documented ranges
// (world-unit keys scaled by the model's bounding radius; Ctrl+click types any valid value),
// text inputs (Enter applies), the help text as tooltip and a reset button on every key that is
// set. Values go through StyleState::set, so a rejected value leaves the style unchanged.
#include "tools/app/viewer/style_controls.h"

#include <map>
#include <string>

namespace ramus::app::viewer {

class StylePanel {
public:
    /// Draws the controls inside the current ImGui window. Returns true when the style changed;
    /// `message` receives the reason a value was rejected.
    bool draw(StyleState& state, float model_radius, std::string& message);

private:
    bool draw_control(StyleState& state, const StyleControl& control,
                      const StyleParameter& parameter, float model_radius, std::string& message);
    std::map<std::string, std::string> edits_; // text inputs being typed
};

/// A float as text that parses back to the same float ("%.9g").
std::string float_text(float value);

} // namespace ramus::app::viewer
