// The viewer's controls without a window: pan (a point at the target's depth follows the cursor
// by exactly the dragged pixels), the style key table (every key of style_parameters() has a
// control whose range is the one set_style_parameter enforces), the style state (set, reset,
// rejected values) and the style file round trip (StyleState::json() read back by
// `ramus render --style-file`'s resolve_style_options gives the same options).
#include "engine/scene/orbit_camera.h"
#include "passes/frame/style_settings.h"
#include "tools/app/style_flags.h"
#include "tools/app/viewer/camera_control.h"
#include "tools/app/viewer/input_script.h"
#include "tools/app/viewer/style_controls.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

using namespace ramus;
using app::viewer::StyleControlKind;
using app::viewer::StyleState;

engine::Bounds box() {
    engine::Bounds b;
    b.min = {-2.0f, -1.0f, 0.0f};
    b.max = {2.0f, 1.5f, 6.0f};
    return b;
}

glm::vec2 project(const engine::CameraMatrices& c, glm::vec3 p, float w, float h) {
    const glm::vec4 clip = c.projection * c.view * glm::vec4(p, 1.0f);
    return {(clip.x / clip.w * 0.5f + 0.5f) * w, (clip.y / clip.w * 0.5f + 0.5f) * h};
}

std::string text_of(float v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.9g", double(v));
    return b;
}

} // namespace

TEST(ViewPan, TargetDepthPointsFollowTheCursor) {
    const float w = 640.0f, h = 480.0f;
    engine::OrbitCameraSpec start;
    start.up = engine::UpAxis::Z;
    app::viewer::CameraControl control(start);
    control.zoom(3); // the pan step scales with the (zoomed) distance
    const float framed = engine::orbit_camera(start, box(), w / h).distance;
    const engine::CameraMatrices before = engine::orbit_camera(control.spec(framed), box(), w / h);
    control.pan(40.0, -25.0, before, 480);
    control.orbit(0.0f); // angles unchanged
    const engine::CameraMatrices after = engine::orbit_camera(control.spec(framed), box(), w / h);
    // The old target lies at the target depth: it moves by the dragged pixels.
    const glm::vec2 p0 = project(before, before.target, w, h);
    const glm::vec2 p1 = project(after, before.target, w, h);
    EXPECT_NEAR(p1.x - p0.x, 40.0f, 1e-2f);
    EXPECT_NEAR(p1.y - p0.y, -25.0f, 1e-2f);
    EXPECT_NEAR(after.distance, before.distance, 1e-5f * before.distance);
    // Orbiting turns about the moved target: it stays at the image centre.
    control.orbit(30.0f, 10.0f);
    const engine::CameraMatrices turned = engine::orbit_camera(control.spec(framed), box(), w / h);
    const glm::vec2 pc = project(turned, after.target, w, h);
    EXPECT_NEAR(pc.x, w / 2, 1e-2f);
    EXPECT_NEAR(pc.y, h / 2, 1e-2f);
    control.reset();
    EXPECT_EQ(control.angles().target_offset, glm::vec3(0.0f));
    EXPECT_EQ(control.spec(framed).distance, 0.0f);
    // Bad input is ignored.
    control.pan(std::nan(""), 1.0, before, 480);
    control.pan(1.0, 1.0, before, 0);
    EXPECT_EQ(control.angles().target_offset, glm::vec3(0.0f));
}

TEST(ViewScript, PanStyleAndShiftKeys) {
    using app::viewer::ScriptEvent;
    const auto events = app::viewer::parse_input_script(
        "1 pan 12 -3.5\n2 key shift+left\n3 style contour-colour 0.1, 0.2,0.3 \n");
    ASSERT_EQ(events.size(), 3u);
    EXPECT_EQ(events[0].kind, ScriptEvent::Kind::pan);
    EXPECT_EQ(events[0].b, -3.5);
    EXPECT_EQ(events[1].key, "shift+left");
    EXPECT_EQ(events[2].kind, ScriptEvent::Kind::style);
    EXPECT_EQ(events[2].key, "contour-colour");
    EXPECT_EQ(events[2].value, "0.1, 0.2,0.3");
    for (const char* bad : {"1 pan 1", "1 style", "1 style ink", "1 key shift+f13"}) {
        EXPECT_THROW(app::viewer::parse_input_script(bad), std::invalid_argument) << bad;
    }
}

TEST(ViewStyleControls, EveryKeyHasATypedControlWithItsValidRange) {
    const auto& params = ramus::frame::style_parameters();
    const auto& controls = app::viewer::style_controls();
    ASSERT_EQ(controls.size(), params.size());
    for (std::size_t i = 0; i < params.size(); ++i) {
        const auto& c = controls[i];
        SCOPED_TRACE(c.key);
        ASSERT_EQ(c.key, params[i].key);
        if (c.kind == StyleControlKind::text) {
            EXPECT_TRUE(c.key == "texture" || c.key == "scalar")
                << "no typed control: give the key a kind in style_settings.cpp";
        }
        ramus::frame::StyleSettings o;
        switch (c.kind) {
        case StyleControlKind::real:
        case StyleControlKind::integer:
            EXPECT_LE(c.lo, c.hi);
            if (c.lo > -FLT_MAX) {
                EXPECT_NO_THROW(ramus::frame::set_style_parameter(o, c.key, text_of(c.lo)));
                const float below = c.kind == StyleControlKind::integer ? c.lo - 1.0f
                                    : c.lo > 0.0f                       ? 0.0f
                                                  : c.lo - std::max(1.0f, std::abs(c.lo));
                EXPECT_THROW(ramus::frame::set_style_parameter(o, c.key, text_of(below)),
                             std::invalid_argument);
            }
            if (c.hi < 1e29f) { // else unbounded
                const bool integral = c.kind == StyleControlKind::integer;
                EXPECT_NO_THROW(ramus::frame::set_style_parameter(
                    o, c.key, integral ? std::to_string((long long)c.hi) : text_of(c.hi)));
                EXPECT_THROW(ramus::frame::set_style_parameter(
                                 o, c.key,
                                 integral
                                     ? std::to_string((long long)c.hi + 2) // floats hold 2^24 + 2
                                     : text_of(c.hi * 1.001f + 1.0f)),
                             std::invalid_argument);
            }
            if (c.slider_lo != c.slider_hi && c.world == 0) {
                EXPECT_GE(c.slider_lo, c.lo);
                EXPECT_LE(c.slider_hi, c.hi);
            }
            break;
        case StyleControlKind::choice:
            ASSERT_FALSE(c.choices.empty());
            for (const std::string& name : c.choices) {
                EXPECT_NO_THROW(ramus::frame::set_style_parameter(o, c.key, name)) << name;
            }
            EXPECT_THROW(ramus::frame::set_style_parameter(o, c.key, "no-such-name"),
                         std::invalid_argument);
            break;
        case StyleControlKind::boolean:
            EXPECT_NO_THROW(ramus::frame::set_style_parameter(o, c.key, "true"));
            EXPECT_NO_THROW(ramus::frame::set_style_parameter(o, c.key, "false"));
            EXPECT_THROW(ramus::frame::set_style_parameter(o, c.key, "maybe"),
                         std::invalid_argument);
            break;
        case StyleControlKind::colour:
            EXPECT_NO_THROW(ramus::frame::set_style_parameter(o, c.key, "0.25,0.5,1"));
            EXPECT_THROW(ramus::frame::set_style_parameter(o, c.key, "0.25,0.5"),
                         std::invalid_argument);
            break;
        case StyleControlKind::styles:
            for (const std::string& name : ramus::frame::style_names()) {
                EXPECT_NO_THROW(ramus::frame::set_style_parameter(o, c.key, name)) << name;
            }
            break;
        case StyleControlKind::text:
            break;
        }
    }
    // Panel groups: the style-specific keys land in their style's group.
    for (const auto& p : params) {
        if (p.key == "hatching-frequency") {
            EXPECT_EQ(app::viewer::style_group(p), "hatching");
        }
        if (p.key == "ambient") {
            EXPECT_EQ(app::viewer::style_group(p), "surface");
        }
    }
}

TEST(ViewStyleState, SetResetAndRejectedValues) {
    StyleState s;
    EXPECT_FALSE(s.is_set("ambient"));
    const float ambient = s.options().params.ambient;
    s.set("ambient", "0.55");
    EXPECT_TRUE(s.is_set("ambient"));
    EXPECT_FLOAT_EQ(s.options().params.ambient, 0.55f);
    EXPECT_TRUE(s.options().is_set("ambient"));
    const unsigned rev = s.revision();
    EXPECT_THROW(s.set("ambient", "3"), std::invalid_argument);
    EXPECT_THROW(s.set("no-such-key", "1"), std::invalid_argument);
    EXPECT_EQ(s.revision(), rev) << "a rejected value leaves the state as it was";
    EXPECT_FLOAT_EQ(s.options().params.ambient, 0.55f);
    s.reset("ambient");
    EXPECT_FALSE(s.is_set("ambient"));
    EXPECT_FALSE(s.options().is_set("ambient"));
    EXPECT_FLOAT_EQ(s.options().params.ambient, ambient);
    EXPECT_EQ(s.text("u-max"), "auto");
}

TEST(ViewStyleState, SavedFileReadsBackIdenticallyInRender) {
    namespace fs = std::filesystem;
    StyleState s;
    s.set("style", "hatching,contour,glow,isolines");
    s.set("shading", "none");
    s.set("colour-map", "coolwarm");
    s.set("base-colour", "0.123456789,0.5,0.9");
    s.set("background", "0.9,0.95,1");
    s.set("specular", "1.25");
    s.set("u-spacing", "0.3000001");
    s.set("hatching-frequency", "7.25");
    s.set("hatching-layers", "3");
    s.set("hatching-seed", "1234");
    s.set("hatching-tilt", "-0.4");
    s.set("hatching-scalar-variation", "on");
    s.set("glow-radius", "1e1");
    s.set("contour-chroma", "false");
    s.set("contour-colour", "0.2, 0.6, 0.3");
    s.set("contour-far", "9"); // before near: each value is validated on the whole style
    s.set("contour-near", "2.5");
    s.set("contour-extrusion", "0.0125");
    s.set("scalar-min", "-3.75");
    s.set("scalar", "geodesic");
    s.set("legend", "false");
    const fs::path dir = fs::temp_directory_path() / "ramus_view_style_test";
    fs::create_directories(dir);
    const fs::path file = dir / "style.json";
    s.save(file);

    app::StyleFlags flags;
    flags.style_file = file.string();
    const ramus::frame::StyleSettings back =
        app::resolve_style_options(flags); // `render --style-file`
    const ramus::frame::StyleSettings& a = s.options();
    EXPECT_EQ(back.set_keys, a.set_keys);
    EXPECT_EQ(back.scalar, a.scalar);
    EXPECT_EQ(back.texture, a.texture);
    EXPECT_EQ(back.contour_extrusion, a.contour_extrusion);
    const passes::CompositeParams &p = a.params, &q = back.params;
    EXPECT_EQ(q.styles, p.styles);
    EXPECT_EQ(q.shading, p.shading);
    EXPECT_EQ(q.colour_map, p.colour_map);
    EXPECT_EQ(q.base_colour, p.base_colour);
    EXPECT_EQ(q.background, p.background);
    EXPECT_EQ(q.specular, p.specular);
    EXPECT_EQ(back.u_spacing, a.u_spacing);
    EXPECT_EQ(back.hatching_frequency, a.hatching_frequency);
    EXPECT_EQ(q.hatching.layers, p.hatching.layers);
    EXPECT_EQ(q.hatching.seed, p.hatching.seed);
    EXPECT_EQ(q.hatching.tilt, p.hatching.tilt);
    EXPECT_EQ(q.hatching.scalar_drives_variation, p.hatching.scalar_drives_variation);
    EXPECT_EQ(back.glow_radius, a.glow_radius);
    EXPECT_EQ(q.contour.chroma_depth, p.contour.chroma_depth);
    EXPECT_EQ(q.contour.colour, p.contour.colour);
    EXPECT_EQ(back.contour_near, a.contour_near);
    EXPECT_EQ(back.contour_far, a.contour_far);
    EXPECT_EQ(back.scalar_min, a.scalar_min);
    EXPECT_EQ(*back.contour_near, 2.5f);
    EXPECT_EQ(*back.scalar_min, -3.75f);
    EXPECT_EQ(q.legend, p.legend);
    EXPECT_FLOAT_EQ(p.base_colour.x, 0.123456789f);
    EXPECT_EQ(p.hatching.layers, 3u);

    // The viewer reads its own file back the same way (`ramus view --style-file`).
    const StyleState again = StyleState::from_flags(flags);
    EXPECT_EQ(again.json(), s.json());
    // Flags override the file, as in `ramus render`.
    flags.values["hatching-frequency"] = "2";
    EXPECT_EQ(StyleState::from_flags(flags).options().hatching_frequency, 2.0f);
    EXPECT_EQ(app::resolve_style_options(flags).hatching_frequency, 2.0f);
    fs::remove_all(dir);
}
