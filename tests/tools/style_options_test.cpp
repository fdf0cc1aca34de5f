// Style options: every parameter parses from a flag and from a JSON style file, with the
// documented defaults and precedence (defaults < file < flags); bad values are one-line errors.
#include "tools/app/style_options.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace {

using ramus::app::StyleOptions;

std::filesystem::path write_temp(const std::string& name, const std::string& text) {
    const auto path = std::filesystem::temp_directory_path() / name;
    std::ofstream(path) << text;
    return path;
}

} // namespace

TEST(StyleOptions, StyleListRoundTrips) {
    namespace p = ramus::passes;
    EXPECT_EQ(ramus::app::parse_style_list("hatching,glow"), p::kStyleHatching | p::kStyleGlow);
    EXPECT_EQ(ramus::app::parse_style_list(" scalar , contour ,hatching"),
              p::kStyleScalar | p::kStyleContour | p::kStyleHatching);
    EXPECT_EQ(ramus::app::parse_style_list("shaded"), 0u);
    std::uint32_t all = 0;
    for (const std::string& name : ramus::app::style_names()) {
        const std::uint32_t bit = ramus::app::parse_style_list(name);
        EXPECT_EQ(ramus::app::style_list_name(bit), name);
        EXPECT_EQ(all & bit, 0u) << name;
        all |= bit;
    }
    EXPECT_EQ(ramus::app::style_names().size(), 11u);
    EXPECT_THROW(ramus::app::parse_style_list("hatching,sparkles"), std::invalid_argument);
    EXPECT_THROW(ramus::app::parse_style_list(" , "), std::invalid_argument);
}

TEST(StyleOptions, DefaultsMatchTheCompositeParams) {
    const ramus::passes::CompositeParams d;
    StyleOptions o;
    for (const auto& p : ramus::app::style_parameters()) {
        if (p.default_value == "auto" || p.key == "texture" || p.key == "scalar") {
            continue;
        }
        // Setting each key to its documented default leaves the defaults unchanged.
        ramus::app::set_style_parameter(o, p.key, p.default_value);
    }
    EXPECT_EQ(o.params.styles, d.styles);
    EXPECT_EQ(o.params.hatching.frequency, d.hatching.frequency);
    EXPECT_EQ(o.params.hatching.layers, d.hatching.layers);
    EXPECT_EQ(o.params.glow_radius, d.glow_radius);
    EXPECT_EQ(o.params.contour.width, d.contour.width);
    EXPECT_EQ(o.params.base_colour, d.base_colour);
    EXPECT_EQ(o.params.shading, d.shading);
    EXPECT_NO_THROW(ramus::app::validate_style_options(o));
}

TEST(StyleOptions, EveryKeyIsSettable) {
    StyleOptions o;
    for (const auto& p : ramus::app::style_parameters()) {
        SCOPED_TRACE(p.key);
        EXPECT_FALSE(p.help.empty());
        std::string value = p.default_value;
        if (value == "auto") {
            value = "2";
        } else if (p.key == "texture") {
            value = "brick.png";
        }
        EXPECT_NO_THROW(ramus::app::set_style_parameter(o, p.key, value));
        EXPECT_TRUE(o.is_set(p.key));
    }
}

TEST(StyleOptions, FlagsParseAndReject) {
    StyleOptions o;
    ramus::app::set_style_parameter(o, "hatching-frequency", "7.5");
    ramus::app::set_style_parameter(o, "glow-colour", "0.1,0.2,0.3");
    ramus::app::set_style_parameter(o, "contour-dashed", "on");
    ramus::app::set_style_parameter(o, "shading", "none");
    ramus::app::set_style_parameter(o, "colour-map", "inferno");
    EXPECT_EQ(o.params.hatching.frequency, 7.5f);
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
            ramus::app::set_style_parameter(o, key, value);
            ADD_FAILURE() << key << " = " << value << " accepted";
        } catch (const std::invalid_argument& e) {
            const std::string what = e.what();
            EXPECT_EQ(what.find('\n'), std::string::npos);
            EXPECT_NE(what.find(key), std::string::npos) << what;
        }
    }
}

TEST(StyleOptions, StyleFileThenFlags) {
    const auto path = write_temp("ramus_style_test.json", R"({
        "style": "hatching,glow",
        "hatching-frequency": 6,
        "hatching-scalar-variation": true,
        "glow-colour": [0.5, 0.25, 1],
        "contour-width": 3
    })");
    ramus::app::StyleFlags flags;
    flags.style_file = path.string();
    flags.values["contour-width"] = "9"; // the flag wins over the file
    const StyleOptions o = ramus::app::resolve_style_options(flags);
    EXPECT_EQ(o.params.styles, ramus::passes::kStyleHatching | ramus::passes::kStyleGlow);
    EXPECT_EQ(o.params.hatching.frequency, 6.0f);
    EXPECT_TRUE(o.params.hatching.scalar_drives_variation);
    EXPECT_EQ(o.params.glow_colour, glm::vec3(0.5f, 0.25f, 1.0f));
    EXPECT_EQ(o.params.contour.width, 9.0f);
    std::filesystem::remove(path);
}

TEST(StyleOptions, BadStyleFilesAreOneLineErrors) {
    for (const std::string text :
         {"{", "[1, 2]", R"({"hatching-frequency": "x"})", R"({"unknown-key": 1})",
          R"({"glow-colour": [{}]})", R"({"style": null})"}) {
        const auto path = write_temp("ramus_style_bad.json", text);
        StyleOptions o;
        try {
            ramus::app::load_style_file(path, o);
            ADD_FAILURE() << text << " accepted";
        } catch (const std::invalid_argument& e) {
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
        }
        std::filesystem::remove(path);
    }
    StyleOptions o;
    EXPECT_THROW(ramus::app::load_style_file("/nonexistent/style.json", o), std::invalid_argument);
}

TEST(StyleOptions, FlagsRegisterOnTheCommand) {
    CLI::App app;
    ramus::app::StyleFlags flags;
    ramus::app::add_style_flags(app, flags);
    const char* argv[] = {
        "x", "--style", "contour,scalar", "--contour-dashed", "true", "--scalar-min", "-2"};
    app.parse(7, const_cast<char**>(argv));
    const StyleOptions o = ramus::app::resolve_style_options(flags);
    EXPECT_EQ(o.params.styles, ramus::passes::kStyleContour | ramus::passes::kStyleScalar);
    EXPECT_TRUE(o.params.contour.dashed);
    EXPECT_EQ(o.params.scalar_min, -2.0f);
    EXPECT_TRUE(o.is_set("scalar-min"));
    EXPECT_FALSE(o.is_set("scalar-max"));
}

TEST(StyleOptions, LengthDefaultsScaleWithTheVesselRadiusAndKeepSetKeys) {
    StyleOptions o;
    ramus::app::set_style_parameter(o, "u-spacing", "7");
    ramus::app::apply_length_defaults(o, 2.0);
    EXPECT_FLOAT_EQ(o.params.hatching.frequency, 5.3f / 2.0f);
    EXPECT_FLOAT_EQ(o.params.hatching.length, 0.45f * 2.0f);
    EXPECT_FLOAT_EQ(o.params.v_max, 1.5f * 2.0f);
    EXPECT_FLOAT_EQ(o.params.stipple_spacing, 0.045f * 2.0f);
    EXPECT_FLOAT_EQ(o.params.u_spacing, 7.0f); // given explicitly: kept
    int scaled = 0;
    for (const auto& p : ramus::app::style_parameters()) {
        if (p.radius_factor != 0.0f) {
            ++scaled;
            EXPECT_EQ(p.default_value, "auto") << p.key;
            EXPECT_NE(p.help.find("r̄"), std::string::npos) << p.key;
        }
    }
    EXPECT_EQ(
        scaled,
        14); // periods, v-max, spacings, hatching f and l, dash, arrow, decal, texture, stipple
    // The glow: 3.8 r̄ at the reference depth, clamped to 0.2 of the height.
    EXPECT_FLOAT_EQ(ramus::app::default_glow_radius_px(1.0, 0.1, 1080), 38.0f);
    EXPECT_FLOAT_EQ(ramus::app::default_glow_radius_px(1.0, 0.001, 1080), 216.0f);
    EXPECT_THROW(ramus::app::apply_length_defaults(o, 0.0), std::invalid_argument);
}

// contour-near/far are auto keys: one given alone is checked on its own range, and the pair is
// ordered only when both are given.
TEST(StyleOptions, ContourDepthRangeIsOrderedOnlyWhenBothAreSet) {
    ramus::app::StyleOptions near_only;
    ramus::app::set_style_parameter(near_only, "contour-near", "2.5");
    EXPECT_NO_THROW(ramus::app::validate_style_options(near_only));
    ramus::app::StyleOptions far_only;
    ramus::app::set_style_parameter(far_only, "contour-far", "0.5");
    EXPECT_NO_THROW(ramus::app::validate_style_options(far_only));
    ramus::app::StyleOptions both = near_only;
    ramus::app::set_style_parameter(both, "contour-far", "1.5");
    EXPECT_THROW(ramus::app::validate_style_options(both), std::invalid_argument);
    ramus::app::set_style_parameter(both, "contour-far", "4");
    EXPECT_NO_THROW(ramus::app::validate_style_options(both));
}
