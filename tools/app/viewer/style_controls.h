#pragma once
// The viewer's live style state. Every control comes from the frame library's one style table
// (passes/frame/style_settings.h style_parameters(): the same keys, kinds, ranges and slider
// ranges as `ramus render --KEY` and style files). The state keeps the text of every key that is
// set (style file, --KEY flags, UI edits) and resolves it into StyleSettings with
// set_style_parameter exactly as `ramus render` does, so a saved style file (json()) reads back
// with `ramus render --style-file` into the same settings (values and set keys). Unset keys keep
// their defaults ("auto" keys are filled from the frame by resolve_style).
#include "passes/frame/style_settings.h"
#include "tools/app/style_flags.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace ramus::app::viewer {

using frame::parse_style_list;
using frame::style_list_name;
using frame::style_names;
using frame::style_parameters;
using frame::StyleParameter;
using StyleControlKind = frame::StyleKind;
using StyleControl = frame::StyleParameter;

/// The control of every key, in table order (frame::style_parameters()).
const std::vector<StyleControl>& style_controls();
/// The key's group in the panel: the style its help text names first (uv/u/v merged), else
/// "surface".
std::string style_group(const StyleControl& parameter);

class StyleState {
public:
    /// Defaults only.
    StyleState();
    /// `ramus render`'s precedence: defaults < style file < flags. Throws std::invalid_argument
    /// for bad files, keys or values.
    static StyleState from_flags(const StyleFlags& flags);

    /// Sets one key (validated on the whole options); throws std::invalid_argument and leaves
    /// the state unchanged when the value is rejected.
    void set(const std::string& key, const std::string& text);
    /// Back to the default (the key is no longer set).
    void reset(const std::string& key);
    bool is_set(const std::string& key) const { return texts_.count(key) != 0; }
    /// The set text, else the documented default (may be "auto" or a description).
    std::string text(const std::string& key) const;
    const frame::StyleSettings& options() const noexcept { return options_; }
    /// Changes with every successful set/reset (lets the viewer cache derived data).
    unsigned revision() const noexcept { return revision_; }

    /// A JSON object of the set keys (numbers, booleans, [r, g, b] arrays, names) in
    /// style_parameters() order: the `--style-file` format.
    std::string json() const;
    /// Writes json() to a file; throws std::invalid_argument when it cannot be written.
    void save(const std::filesystem::path& path) const;

private:
    static frame::StyleSettings resolve(const std::map<std::string, std::string>& texts);

    std::map<std::string, std::string> texts_;
    frame::StyleSettings options_;
    unsigned revision_ = 0;
};

} // namespace ramus::app::viewer
