#pragma once
// Style options of `ramus render` / `ramus demo` (paper Sections 4.2-4.4; passes/composite_pass.h):
// every compositing parameter has one key, used as the CLI flag `--KEY VALUE` and as the key of a
// flat JSON object in a style file (`--style-file F`, e.g. {"style": "hatching,glow",
// "hatching-frequency": 6, "glow-colour": [0.1, 0.3, 0.9]}). Precedence: defaults < style file <
// flags. Values: numbers, booleans (true/false/1/0/on/off), colours "r,g,b" (linear, 0..1; JSON
// arrays too), names. Keys whose default is "auto" are filled from the frame (camera, mesh) unless
// set. `ramus render --help` lists all keys with their defaults (style_parameters()).
#include "passes/composite_pass.h"

#include <CLI/CLI.hpp>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace ramus::app {

/// Style names in --style (comma separated): uv, u, v, isolines, hatching, glow, contour, decals,
/// texture, stipple, scalar; "shaded" is the plain shaded surface (no bits). Throws
/// std::invalid_argument naming an unknown style or for an empty list.
std::uint32_t parse_style_list(std::string_view list);
/// The names of the bits, comma separated (inverse of parse_style_list; "shaded" for 0).
std::string style_list_name(std::uint32_t styles);
/// All style names, in the documented order.
const std::vector<std::string>& style_names();

struct StyleOptions {
    passes::CompositeParams params;
    std::filesystem::path texture;  ///< --texture PNG; empty: the built-in brick texture
    std::string scalar;             ///< --scalar NAME|FILE; empty: first extra field, else U
    float contour_extrusion = 0.0f; ///< contour geometry d (world); 0: auto (~1 px)
    std::set<std::string> set_keys; ///< keys given by a style file or a flag

    bool is_set(const std::string& key) const { return set_keys.count(key) != 0; }
};

struct StyleParameter {
    std::string key;
    std::string default_value; ///< as text; "auto" where the frame decides
    std::string help;
};

/// Every key, in the order of --help.
const std::vector<StyleParameter>& style_parameters();

/// Sets one key from text. Throws std::invalid_argument ("--KEY: ...") for an unknown key or a
/// bad value (not a number, out of range, unknown name). Records the key in set_keys.
void set_style_parameter(StyleOptions& options, std::string_view key, std::string_view value);

/// Applies a style file: a JSON object of keys (numbers, booleans, strings, arrays of 3 numbers).
/// Throws std::invalid_argument for unreadable files, bad JSON or bad keys/values.
void load_style_file(const std::filesystem::path& path, StyleOptions& options);

/// Checks the combined parameters (passes::validate_composite_params) and converts its error to
/// std::invalid_argument.
void validate_style_options(const StyleOptions& options);

/// Raw flag values collected by CLI11 (each key's text, empty when not given).
struct StyleFlags {
    std::string style_file;
    std::map<std::string, std::string> values;
};

/// Adds --style-file and one `--KEY` option per style parameter to a subcommand.
void add_style_flags(CLI::App& command, StyleFlags& flags);

/// Defaults, then the style file, then the flags; validated.
StyleOptions resolve_style_options(const StyleFlags& flags);

} // namespace ramus::app
