#pragma once
// The viewer's live style state and the control it offers for each style key of
// tools/app/style_options.h (style_parameters(): the same keys as `ramus render --KEY` and style
// files). The state keeps the text of every key that is set (style file, --KEY flags, UI edits),
// in the order of style_parameters(), and resolves it into StyleOptions with set_style_parameter
// exactly as `ramus render` does, so a saved style file (json()) reads back with
// load_style_file / `ramus render --style-file` into the same options (values and set keys).
// Unset keys keep their defaults ("auto" keys are filled from the frame by the renderer).
//
// style_options.h documents the keys but not their value kinds or ranges: style_controls() is
// this viewer's table of them (the ranges mirror set_style_parameter's validation, checked by
// tests/tools/view_style_test.cpp); a key missing from it gets a text input.
#include "tools/app/style_options.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace ramus::app::viewer {

enum class StyleControlKind { styles, choice, boolean, colour, real, integer, text };

struct StyleControl {
    std::string key;
    StyleControlKind kind = StyleControlKind::text;
    /// real/integer: the valid range set_style_parameter accepts (±FLT_MAX: unbounded).
    float lo = 0.0f, hi = 0.0f;
    /// The slider's range; world = true: in units of the model's bounding radius (world-unit
    /// keys), world = -1 marks inverse world units (per world unit). slider_lo == slider_hi: a
    /// drag field without fixed range.
    float slider_lo = 0.0f, slider_hi = 0.0f;
    int world = 0;
    std::vector<std::string> choices; ///< choice: the accepted names
};

/// The control of every key of style_parameters(), in that order (unknown keys: kind text).
const std::vector<StyleControl>& style_controls();
/// The key's group in the panel: the style its help text names first (uv/u/v merged), else
/// "surface".
std::string style_group(const StyleParameter& parameter);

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
    const StyleOptions& options() const noexcept { return options_; }
    /// Changes with every successful set/reset (lets the viewer cache derived data).
    unsigned revision() const noexcept { return revision_; }

    /// A JSON object of the set keys (numbers, booleans, [r, g, b] arrays, names) in
    /// style_parameters() order: the `--style-file` format.
    std::string json() const;
    /// Writes json() to a file; throws std::invalid_argument when it cannot be written.
    void save(const std::filesystem::path& path) const;

private:
    static StyleOptions resolve(const std::map<std::string, std::string>& texts);

    std::map<std::string, std::string> texts_;
    StyleOptions options_;
    unsigned revision_ = 0;
};

} // namespace ramus::app::viewer
