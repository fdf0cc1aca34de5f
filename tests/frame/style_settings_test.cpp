// Style options: every parameter parses from a flag and from a JSON style file, with the
// documented defaults and precedence (defaults < file < flags); bad values are one-line errors.
#include "engine/core/error.h"
#include "passes/frame/style_presets.h"
#include "passes/frame/style_settings.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace {

using ramus::frame::StyleSettings;

std::filesystem::path write_temp(const std::string& name, const std::string& text) {
    const auto path = std::filesystem::temp_directory_path() / name;
    std::ofstream(path) << text;
    return path;
}

} // namespace

TEST(StyleSettings, StyleListRoundTrips) {
    namespace p = ramus::passes;
    EXPECT_EQ(ramus::frame::parse_style_list("hatching,glow"), p::kStyleHatching | p::kStyleGlow);
    EXPECT_EQ(ramus::frame::parse_style_list(" scalar , contour ,hatching"),
              p::kStyleScalar | p::kStyleContour | p::kStyleHatching);
    EXPECT_EQ(ramus::frame::parse_style_list("shaded"), 0u);
    std::uint32_t all = 0;
    for (const std::string& name : ramus::frame::style_names()) {
        const std::uint32_t bit = ramus::frame::parse_style_list(name);
        EXPECT_EQ(ramus::frame::style_list_name(bit), name);
        EXPECT_EQ(all & bit, 0u) << name;
        all |= bit;
    }
    EXPECT_EQ(ramus::frame::style_names().size(), 12u);
    EXPECT_THROW(ramus::frame::parse_style_list("hatching,sparkles"), std::invalid_argument);
    EXPECT_THROW(ramus::frame::parse_style_list(" , "), std::invalid_argument);
}

TEST(StyleSettings, DefaultsMatchTheCompositeParams) {
    const ramus::passes::CompositeParams d;
    StyleSettings o;
    for (const auto& p : ramus::frame::style_parameters()) {
        if (p.default_value == "auto" || p.key == "texture" || p.key == "scalar") {
            continue;
        }
        // Setting each key to its documented default leaves the defaults unchanged.
        ramus::frame::set_style_parameter(o, p.key, p.default_value);
    }
    EXPECT_EQ(o.params.styles, d.styles);
    EXPECT_EQ(o.params.hatching.frequency, d.hatching.frequency);
    EXPECT_EQ(o.params.hatching.layers, d.hatching.layers);
    EXPECT_EQ(o.params.glow_radius, d.glow_radius);
    EXPECT_EQ(o.params.contour.width, d.contour.width);
    EXPECT_EQ(o.params.base_colour, d.base_colour);
    EXPECT_EQ(o.params.shading, d.shading);
    EXPECT_NO_THROW(ramus::frame::validate_style_settings(o));
}

TEST(StyleSettings, EveryKeyIsSettable) {
    StyleSettings o;
    for (const auto& p : ramus::frame::style_parameters()) {
        SCOPED_TRACE(p.key);
        EXPECT_FALSE(p.help.empty());
        std::string value = p.default_value;
        if (value == "auto") {
            value = "2";
        } else if (p.key == "texture") {
            value = "brick.png";
        }
        EXPECT_NO_THROW(ramus::frame::set_style_parameter(o, p.key, value));
        EXPECT_TRUE(o.is_set(p.key));
    }
}

TEST(StyleSettings, FlagsParseAndReject) {
    StyleSettings o;
    ramus::frame::set_style_parameter(o, "hatching-frequency", "7.5");
    ramus::frame::set_style_parameter(o, "glow-colour", "0.1,0.2,0.3");
    ramus::frame::set_style_parameter(o, "contour-dashed", "on");
    ramus::frame::set_style_parameter(o, "shading", "none");
    ramus::frame::set_style_parameter(o, "colour-map", "inferno");
    EXPECT_EQ(o.hatching_frequency, 7.5f);
    EXPECT_EQ(o.params.glow_colour, glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_TRUE(o.params.contour.dashed);
    EXPECT_FALSE(o.params.shading);
    EXPECT_EQ(o.params.colour_map, ramus::passes::ColourMap::Inferno);
    for (auto [key, value] :
         std::vector<std::pair<std::string, std::string>>{{"hatching-frequency", "abc"},
                                                          {"hatching-frequency", "-1"},
                                                          {"hatching-frequency", "nan"},
                                                          {"hatching-layers", "0"},
                                                          {"hatching-layers", "2.5"},
                                                          {"glow-colour", "0.1,0.2"},
                                                          {"glow-colour", "0.1,0.2,3"},
                                                          {"contour-dashed", "maybe"},
                                                          {"shading", "phong"},
                                                          {"colour-map", "jet"},
                                                          {"no-such-key", "1"}}) {
        try {
            ramus::frame::set_style_parameter(o, key, value);
            ADD_FAILURE() << key << " = " << value << " accepted";
        } catch (const std::invalid_argument& e) {
            const std::string what = e.what();
            EXPECT_EQ(what.find('\n'), std::string::npos);
            EXPECT_NE(what.find(key), std::string::npos) << what;
        }
    }
}

TEST(StyleSettings, StyleFileThenFlags) {
    const auto path = write_temp("ramus_style_test.json", R"({
        "style": "hatching,glow",
        "hatching-frequency": 6,
        "hatching-scalar-variation": true,
        "glow-colour": [0.5, 0.25, 1],
        "contour-width": 3
    })");
    // The flag wins over the file.
    const StyleSettings o = ramus::frame::make_style_settings(path, {{"contour-width", "9"}});
    EXPECT_EQ(o.params.styles, ramus::passes::kStyleHatching | ramus::passes::kStyleGlow);
    EXPECT_EQ(o.hatching_frequency, 6.0f);
    EXPECT_TRUE(o.params.hatching.scalar_drives_variation);
    EXPECT_EQ(o.params.glow_colour, glm::vec3(0.5f, 0.25f, 1.0f));
    EXPECT_EQ(o.params.contour.width, 9.0f);
    std::filesystem::remove(path);
}

TEST(StyleSettings, BadStyleFilesAreOneLineErrors) {
    for (const std::string text :
         {"{", "[1, 2]", R"({"hatching-frequency": "x"})", R"({"unknown-key": 1})",
          R"({"glow-colour": [{}]})", R"({"style": null})"}) {
        const auto path = write_temp("ramus_style_bad.json", text);
        StyleSettings o;
        try {
            ramus::frame::load_style_file(path, o);
            ADD_FAILURE() << text << " accepted";
        } catch (const ramus::engine::Error& e) {
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
        }
        std::filesystem::remove(path);
    }
    StyleSettings o;
    EXPECT_THROW(ramus::frame::load_style_file("/nonexistent/style.json", o), ramus::engine::Error);
}

TEST(StyleSettings, LengthDefaultsScaleWithTheVesselRadiusAndKeepSetKeys) {
    StyleSettings o;
    ramus::frame::set_style_parameter(o, "u-spacing", "7");
    ramus::passes::CompositeParams p = o.params;
    ramus::frame::resolve_lengths(o, 2.0, p);
    EXPECT_FLOAT_EQ(p.hatching.length, 2.5f * 2.0f);
    EXPECT_FLOAT_EQ(p.v_max, 1.5f * 2.0f);
    EXPECT_FLOAT_EQ(p.stipple_spacing, 0.045f * 2.0f);
    EXPECT_FLOAT_EQ(p.u_spacing, 7.0f);             // given explicitly: kept
    EXPECT_FALSE(o.hatching_frequency.has_value()); // automatic until resolved
    EXPECT_EQ(o.u_spacing, 7.0f);
    int scaled = 0;
    for (const auto& p : ramus::frame::style_parameters()) {
        if (p.radius_factor != 0.0f) {
            ++scaled;
            EXPECT_EQ(p.default_value, "auto") << p.key;
            EXPECT_NE(p.help.find("r̄"), std::string::npos) << p.key;
        }
    }
    EXPECT_EQ(scaled,
              13); // periods, v-max, spacings, hatching l, dash, arrow, decal, texture, stipple
    // The glow: 3.8 r̄ at the reference depth, clamped to 0.2 of the height.
    EXPECT_FLOAT_EQ(ramus::frame::default_glow_radius_px(1.0, 0.1, 1080), 38.0f);
    EXPECT_FLOAT_EQ(ramus::frame::default_glow_radius_px(1.0, 0.001, 1080), 216.0f);
    EXPECT_THROW(ramus::frame::resolve_lengths(o, 0.0, p), std::invalid_argument);
}

// The automatic hatching frequency: a stroke period of r̄ / 4 while that is 8..16 pixels at the
// reference depth, else the nearer bound (U is in world units, the strokes must resolve on screen).
TEST(StyleSettings, HatchingFrequencyFollowsTheOnScreenVesselRadius) {
    using ramus::frame::default_hatching_frequency;
    EXPECT_FLOAT_EQ(default_hatching_frequency(2.0, 0.05), 2.0f);       // 10 px: 1 / (r̄ / 4)
    EXPECT_FLOAT_EQ(default_hatching_frequency(2.0, 0.5), 1.0f / 4.0f); // 1 px: 8 px period
    EXPECT_FLOAT_EQ(default_hatching_frequency(2.0, 0.001), 62.5f);     // 500 px: 16 px period
    EXPECT_FLOAT_EQ(default_hatching_frequency(2000.0, 50.0), 0.002f);  // same in millimetres
    EXPECT_FLOAT_EQ(default_hatching_frequency(2.0, 0.0), 2.0f);        // no pixel size: r̄ / 4
    StyleSettings given;
    ramus::frame::set_style_parameter(given, "hatching-frequency", "7.5");
    EXPECT_EQ(given.hatching_frequency, 7.5f); // explicit values are kept as given
    for (const auto& p : ramus::frame::style_parameters()) {
        if (p.key == "hatching-frequency" || p.key == "hatching-length") {
            EXPECT_EQ(p.default_value, "auto") << p.key;
            EXPECT_NE(p.help.find("r̄"), std::string::npos) << p.key;
        }
        if (p.key == "hatching-frequency") {
            EXPECT_NE(p.help.find("8..16 pixels"), std::string::npos) << p.help;
        }
    }
}

// contour-near/far are auto keys: one given alone is checked on its own range, and the pair is
// ordered only when both are given.
TEST(StyleSettings, ContourDepthRangeIsOrderedOnlyWhenBothAreSet) {
    ramus::frame::StyleSettings near_only;
    ramus::frame::set_style_parameter(near_only, "contour-near", "2.5");
    EXPECT_NO_THROW(ramus::frame::validate_style_settings(near_only));
    ramus::frame::StyleSettings far_only;
    ramus::frame::set_style_parameter(far_only, "contour-far", "0.5");
    EXPECT_NO_THROW(ramus::frame::validate_style_settings(far_only));
    ramus::frame::StyleSettings both = near_only;
    ramus::frame::set_style_parameter(both, "contour-far", "1.5");
    EXPECT_THROW(ramus::frame::validate_style_settings(both), std::invalid_argument);
    ramus::frame::set_style_parameter(both, "contour-far", "4");
    EXPECT_NO_THROW(ramus::frame::validate_style_settings(both));
}
