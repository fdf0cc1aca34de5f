#pragma once
// Typed style settings of the illustrative frame (paper Sections 4.2-4.4; passes/composite_pass.h)
// and their one parameter table. Every compositing parameter has one key, used as the CLI flag
// `--KEY VALUE` (tools/app/style_flags.h generates the flags from the table), as the key of a flat
// JSON style file ({"style": "hatching,glow", "hatching-frequency": 6, "glow-colour": [0.1, 0.3,
// 0.9]}) and as a viewer control (kind, range and slider range come from the same row).
// Precedence: defaults < style file < flags. Values: numbers, booleans (true/false/1/0/on/off),
// colours "r,g,b" (linear, 0..1; JSON arrays too), names.
//
// Automatic values are std::optional in StyleSettings (nullopt = automatic) and are filled in one
// place, resolve_style() (illustrative_frame.h), from the mesh, the camera and the scalar: world
// lengths from r̄ (the mesh's mean vessel radius), the glow radius and the hatching frequency
// from r̄ on screen, the U and scalar ranges, the contour depth range and the contour extrusion.
#include "passes/composite_pass.h"

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace ramus::frame {

/// Style names in --style (comma separated): uv, u, v, isolines, hatching, glow, contour, decals,
/// texture, stipple, scalar, branches; "shaded" is the plain shaded surface (no bits). Throws
/// std::invalid_argument naming an unknown style or for an empty list.
std::uint32_t parse_style_list(std::string_view list);
/// The names of the bits, comma separated (inverse of parse_style_list; "shaded" for 0).
std::string style_list_name(std::uint32_t styles);
/// All style names, in the documented order.
const std::vector<std::string>& style_names();

/// How V is computed each frame: per frame from the contours (the paper's), or coherent —
/// carried on the surface from the previous frame and pulled towards the per-frame V
/// (passes/v_coherent_pass.h, frame/v_history.h).
enum class VMode { frame, coherent };

struct StyleSettings {
    /// Explicit values. Fields that have an automatic counterpart below are overwritten by
    /// resolve_style().
    passes::CompositeParams params;
    std::filesystem::path texture; ///< --texture PNG; empty: the built-in brick texture
    std::string scalar;            ///< --scalar NAME|FILE; empty: first extra field, else U
    VMode v_mode = VMode::frame;   ///< --v-mode
    float v_blend = 0.05f;         ///< --v-blend: coherent V's pull per moving frame, (0, 1]

    // Automatic from the frame (nullopt: resolve_style decides).
    std::optional<float> u_max;              ///< the mesh's maximum U
    std::optional<float> glow_radius;        ///< pixels: 3.8 r̄ at the reference depth
    std::optional<float> contour_near;       ///< the model's nearest depth
    std::optional<float> contour_far;        ///< its farthest depth
    std::optional<float> scalar_min;         ///< the scalar's minimum
    std::optional<float> scalar_max;         ///< ... and maximum
    std::optional<float> contour_extrusion;  ///< world units; auto: 1.2 px at every depth
    std::optional<float> hatching_frequency; ///< per world unit; default_hatching_frequency
    // World lengths (auto: radius_factor × r̄^radius_power of their table row).
    std::optional<float> u_period, v_period, v_max, u_spacing, v_spacing;
    std::optional<float> hatching_length;
    std::optional<float> contour_dash_spacing, contour_arrow_spacing;
    std::optional<float> decal_u, decal_v, texture_u, texture_v, stipple_spacing;

    std::set<std::string, std::less<>> set_keys; ///< keys given by a style file or a flag
    bool is_set(std::string_view key) const { return set_keys.count(key) != 0; }
};

enum class StyleKind { styles, choice, boolean, colour, real, integer, text };

/// One row of the table: what the CLI, the style file and the viewer know of a key.
struct StyleParameter {
    std::string key;
    StyleKind kind = StyleKind::text;
    std::string default_value; ///< as text; "auto" where the frame decides
    std::string help;
    float lo = 0.0f, hi = 0.0f; ///< real/integer: the accepted range
    /// The viewer's slider range; world != 0: in units of the model's bounding radius raised to
    /// `world` (1 lengths, -1 frequencies). slider_lo == slider_hi: a drag field.
    float slider_lo = 0.0f, slider_hi = 0.0f;
    int world = 0;
    std::vector<std::string> choices; ///< choice: the accepted names
    /// World-unit keys whose default scales with the mesh: radius_factor × r̄^radius_power
    /// (power 1: a length, -1: a frequency per length); 0: none.
    float radius_factor = 0.0f;
    int radius_power = 0;
};

/// Every key, in the order of --help.
const std::vector<StyleParameter>& style_parameters();

/// Sets one key from text. Throws std::invalid_argument ("--KEY: ...") for an unknown key or a
/// bad value (not a number, out of range, unknown name). Records the key in set_keys.
void set_style_parameter(StyleSettings& settings, std::string_view key, std::string_view value);

/// The text of one JSON style-file value (numbers, booleans, names, arrays of numbers or names
/// joined by commas). Throws std::invalid_argument for other values.
std::string style_value_text(const nlohmann::json& value, std::string_view key);

/// A style file's keys and value texts (in file order). Throws engine::Error (bad input) for
/// unreadable files, bad JSON or unsupported values.
std::vector<std::pair<std::string, std::string>> read_style_file(const std::filesystem::path& path);
/// The same from the file's text; `where` names it in errors.
std::vector<std::pair<std::string, std::string>> parse_style_text(std::string_view text,
                                                                  const std::string& where);

/// Applies a style file: read_style_file, then set_style_parameter per key.
void load_style_file(const std::filesystem::path& path, StyleSettings& settings);

/// The style-file JSON (2-space indented) of key texts, in table order: booleans, [r, g, b]
/// arrays and numbers as JSON values, everything else as strings. Reads back with
/// load_style_file into the same settings.
std::string style_file_json(const std::map<std::string, std::string>& texts);

/// World length of a length key: the explicit value, else radius_factor × r̄^radius_power.
/// Throws std::invalid_argument for a key without a radius rule or a non-positive radius.
float style_length(const StyleSettings& settings, std::string_view key, double vessel_radius);

/// Every length key's world value (style_length) into its parameter, and contour-width = 0.15 r̄
/// with contour-world-width unless given.
void resolve_lengths(const StyleSettings& settings, double vessel_radius,
                     passes::CompositeParams& params);

/// Glow radius in pixels at the reference depth when glow-radius is not set: 3.8 r̄ in world
/// units at that depth (pixel_world = the world size of one pixel there), within
/// [2, 0.2 height] pixels (a glow reaching over the whole frame says nothing).
float default_glow_radius_px(double vessel_radius, double pixel_world, std::uint32_t height);

/// Hatching frequency f (strokes per world unit of U) when hatching-frequency is not set: a
/// stroke period of r̄ / 4, kept within 8..16 pixels at the reference depth (pixel_world = the
/// world size of one pixel there; ignored when not positive). U is in world units, so a fixed
/// f / r̄ alone gives sub-pixel strokes that blur into grey wherever r̄ is small on screen; the
/// strokes' pixel width follows the period (hatching-width is a fraction of it).
float default_hatching_frequency(double vessel_radius, double pixel_world);

/// Checks the explicit parameters (passes::validate_composite_params, automatic values stood in
/// for) and converts its error to std::invalid_argument.
void validate_style_settings(const StyleSettings& settings);

/// Defaults, then a style file (empty: none), then key/value texts (flags); validated.
StyleSettings make_style_settings(const std::filesystem::path& style_file,
                                  const std::map<std::string, std::string>& values);

} // namespace ramus::frame
