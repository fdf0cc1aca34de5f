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
    /// World-unit keys whose default scales with the mesh (apply_length_defaults): the default is
    /// radius_factor * r̄^radius_power (power 1: a length, -1: a frequency per length); 0: none.
    float radius_factor = 0.0f;
    int radius_power = 0;
};

/// Every key, in the order of --help.
const std::vector<StyleParameter>& style_parameters();

/// Sets one key from text. Throws std::invalid_argument ("--KEY: ...") for an unknown key or a
/// bad value (not a number, out of range, unknown name). Records the key in set_keys.
void set_style_parameter(StyleOptions& options, std::string_view key, std::string_view value);

/// Applies a style file: a JSON object of keys (numbers, booleans, strings, arrays of 3 numbers).
/// Throws std::invalid_argument for unreadable files, bad JSON or bad keys/values.
void load_style_file(const std::filesystem::path& path, StyleOptions& options);

/// The scaling rule of the world-unit defaults. r̄ is the mesh's characteristic vessel radius
/// (frame_renderer.h MeshScale: 2 |volume| / area, the area-weighted mean tube radius). Every
/// style length in world units that is not set (flag or style file) becomes
/// radius_factor * r̄^radius_power (see style_parameters()), so a mesh in metres and the same mesh
/// in millimetres give the same image. The factors reproduce the former fixed defaults on the
/// built-in demo tree (r̄ = 1.327). Keys given explicitly are kept as given.
void apply_length_defaults(StyleOptions& options, double vessel_radius);

/// Glow radius in pixels at the reference depth when glow-radius is not set: 3.8 r̄ in world
/// units at that depth (pixel_world = the world size of one pixel there), within
/// [2, 0.2 height] pixels (a glow reaching over the whole frame says nothing).
float default_glow_radius_px(double vessel_radius, double pixel_world, std::uint32_t height);

/// Checks the combined parameters (passes::validate_composite_params) and converts its error to
/// std::invalid_argument.
void validate_style_options(const StyleOptions& options);

/// A named style: "key=value;key=value" assignments (as set_style_parameter takes them) and the
/// paper figure it reproduces.
struct StylePreset {
    std::string name;
    std::string spec;
    std::string figure;
};

/// The `ramus demo` gallery (docs/gallery/README.md): one preset per style plus the combinations
/// of the paper's Figures 10 and 17.
const std::vector<StylePreset>& demo_gallery();

/// Options of a preset; pixel sizes (contour width, line width) are tuned for 480 rows and
/// scaled up for taller images. Throws std::invalid_argument for a bad spec.
StyleOptions preset_style_options(const StylePreset& preset, std::uint32_t height);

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
