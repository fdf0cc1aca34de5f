#pragma once
// `ramus view`: the interactive window on the same FrameRenderer (render graph and passes) as
// headless `ramus render`. See tools/app/view_command.cpp for the command line and
// tools/app/viewer/*.h for the parts (window, presenter, camera control, script, param worker).
#include "engine/scene/orbit_camera.h"
#include "passes/shade_pass.h"
#include "tools/app/viewer/input_script.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ramus::app::viewer {

struct ViewerOptions {
    std::filesystem::path mesh; ///< empty: the built-in demo vessel tree
    std::uint32_t width = 1280, height = 720;
    engine::OrbitCameraSpec camera; ///< initial view
    passes::ShadeParams shade;
    bool vsync = true;
    bool validate = false;
    bool verbose = false;
    /// Background parameterization (clean, root, U); off shows the file's fields as they are.
    bool parameterize = true;
    /// Non-interactive: render this many frames, then save `screenshot` and exit (0 = interactive).
    std::uint64_t frames = 0;
    float orbit_deg = 0.0f; ///< total azimuth over the `frames`
    std::filesystem::path screenshot;
    bool screenshot_ui = false; ///< the screenshot includes the UI overlay and glyphs
    bool show_ui = true;
    std::vector<ScriptEvent> script;
    std::filesystem::path style_out = "ramus-style.json"; ///< where the UI saves the style
};

/// Runs the window until it closes (or the frames are done). Returns the exit code; throws
/// engine::Error / geometry::Error for failures (no display, device, bad mesh).
int run_viewer(const ViewerOptions& options);

/// The style as JSON text (`ramus view --style FILE.json` reads it back).
std::string shade_style_json(const passes::ShadeParams& shade);
/// Parses shade_style_json output (missing keys keep `base`'s values); throws
/// std::invalid_argument for malformed JSON or values out of range.
passes::ShadeParams parse_shade_style_json(const std::string& text,
                                           const passes::ShadeParams& base = {});

} // namespace ramus::app::viewer
