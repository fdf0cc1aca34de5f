#pragma once
// `ramus view`: the interactive window on the same FrameRenderer (render graph and passes) as
// headless `ramus render`. See tools/app/view_command.cpp for the command line and
// tools/app/viewer/*.h for the parts (window, presenter, camera control, script, param worker).
#include "engine/scene/orbit_camera.h"
#include "tools/app/viewer/input_script.h"
#include "tools/app/viewer/style_controls.h"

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
    /// The style (passes/frame/style_settings.h keys). The illustrative frame (render_styled) is
    /// drawn once the mesh has U (background parameterization or a PARAM.ply), or from the start
    /// when `styled` is set (any style flag or file given); before that, the shaded frame.
    StyleState style;
    bool styled = false;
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
    /// Where J / "save style" writes the style file (`ramus render --style-file` reads it).
    std::filesystem::path style_out = "ramus-style.json";
};

/// Runs the window until it closes (or the frames are done). Returns the exit code; throws
/// engine::Error / geometry::Error for failures (no display, device, bad mesh).
int run_viewer(const ViewerOptions& options);

} // namespace ramus::app::viewer
