// `ramus view [MESH|PARAM.ply] [--size WxH] [--camera az,el] [--up y|z]
//             [--style a,b,... --style-file F --KEY VALUE ...] [--style-out FILE.json]
//             [--vsync on|off] [--param on|off] [--frames N --screenshot FILE.png --orbit DEG]
//             [--script FILE] [--screenshot-ui] [--no-ui] [--validate] [--verbose]`
// The interactive window (tools/app/viewer/): without MESH the built-in demo vessel tree. The
// style flags are `ramus render`'s (tools/app/style_flags.h); with any of them the
// illustrative frame is drawn from the start, else once the mesh has U.
// Mouse: left drag orbits, middle or shift+left drag pans, wheel zooms, left click picks a new
// source vertex (U recomputed). Keys: arrows orbit, shift+arrows pan, +/- zoom, R (Home) resets
// the view, S screenshot, J save the style file, V vsync, H hide UI, Q/Esc quit. With --frames N it
// renders N frames (orbiting by --orbit degrees in total, the last frame at the full angle), saves
// the last one to --screenshot and exits 0, printing "camera AZ,EL size WxH frames N" on stdout.
#include "tools/app/commands.h"

#include "tools/app/cli_options.h"
#include "tools/app/style_flags.h"
#if defined(RAMUS_HAVE_VIEWER)
#include "tools/app/viewer/viewer_app.h"
#endif

#include <algorithm>
#include <cmath>
#include <malloc.h>
#include <memory>
#include <stdexcept>
#include <string>

namespace ramus::app {
namespace {

struct ViewArgs {
    std::string mesh;
    std::string size = "1280x720";
    std::string camera;
    std::string up;
    StyleFlags style;
    std::string style_out = "ramus-style.json";
    std::string vsync = "on";
    std::string param = "on";
    long long frames = 0;
    std::string screenshot;
    double orbit = 0.0;
    std::string script;
    bool screenshot_ui = false;
    bool no_ui = false;
    bool validate = false;
    bool verbose = false;
};

bool on_off(const std::string& value, const char* option) {
    if (value == "on")
        return true;
    if (value == "off")
        return false;
    throw std::invalid_argument(std::string(option) + " must be 'on' or 'off', not '" + value +
                                "'");
}

int run_view(const ViewArgs& args) {
    // A fixed mmap threshold (no dynamic growth) and no trimming below 256 MiB: each new source
    // reuses the pages of the last one instead of faulting fresh ones in, while the Vulkan
    // driver's large zeroed allocations still come from mmap.
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
#if !defined(RAMUS_HAVE_VIEWER)
    (void)args;
    (void)on_off;
    throw std::runtime_error("this ramus was built without the viewer (RAMUS_BUILD_VIEWER=OFF)");
#else
    viewer::ViewerOptions o;
    const ImageSize size = parse_image_size(args.size);
    o.width = size.width;
    o.height = size.height;
    if (!args.camera.empty()) {
        o.camera = parse_camera(args.camera);
    }
    // The demo tree grows along +Z (as in `ramus demo`); files default to Y up like `render`.
    o.camera.up = args.up.empty() ? (args.mesh.empty() ? engine::UpAxis::Z : engine::UpAxis::Y)
                                  : parse_up_axis(args.up);
    o.mesh = args.mesh;
    o.vsync = on_off(args.vsync, "--vsync");
    o.parameterize = on_off(args.param, "--param");
    if (args.frames < 0 || args.frames > 1000000) {
        throw std::invalid_argument("--frames must be within 0..1000000");
    }
    o.frames = static_cast<std::uint64_t>(args.frames);
    if (!std::isfinite(args.orbit) || std::abs(args.orbit) > 36000.0) {
        throw std::invalid_argument("--orbit must be a finite angle within ±36000 degrees");
    }
    o.orbit_deg = static_cast<float>(args.orbit);
    if (o.frames == 0 && (!args.screenshot.empty() || args.orbit != 0.0)) {
        throw std::invalid_argument("--screenshot and --orbit need --frames N");
    }
    o.screenshot = args.screenshot;
    o.screenshot_ui = args.screenshot_ui;
    o.show_ui = !args.no_ui;
    o.validate = args.validate;
    o.verbose = args.verbose;
    o.style_out = args.style_out;
    if (!args.script.empty()) {
        o.script = viewer::read_input_script(args.script);
    }
    o.style = viewer::StyleState::from_flags(args.style);
    o.styled = !args.style.style_file.empty();
    for (const auto& [key, value] : args.style.values) {
        o.styled = o.styled || !value.empty();
    }
    return viewer::run_viewer(o);
#endif
}

} // namespace

void add_view_command(CLI::App& root, CommandRun& run) {
    auto args = std::make_shared<ViewArgs>();
    CLI::App* sub = root.add_subcommand(
        "view", "interactive window: orbit/zoom, live style, pick a source vertex for U");
    sub->add_option("mesh", args->mesh,
                    "mesh or PARAM.ply from `ramus param` (default: the built-in demo tree)");
    sub->add_option("--size", args->size, "window size WIDTHxHEIGHT (default 1280x720)");
    sub->add_option("--camera", args->camera, "initial orbit camera azimuth,elevation[,distance]");
    sub->add_option("--up", args->up,
                    "world axis up on screen: y or z (default z for the demo "
                    "tree, y for files)");
    sub->add_option("--style-out", args->style_out,
                    "where J saves the style file for --style-file (ramus-style.json)");
    sub->add_option("--vsync", args->vsync, "on (FIFO, default) or off (MAILBOX/IMMEDIATE)");
    sub->add_option("--param", args->param,
                    "on (default): parameterize in the background; off: show the file as is");
    sub->add_option("--frames", args->frames, "render N frames, save --screenshot, exit");
    sub->add_option("--screenshot", args->screenshot, "PNG of the last frame (with --frames)");
    sub->add_option("--orbit", args->orbit, "total azimuth in degrees over the --frames");
    sub->add_option("--script", args->script, "replay timed input events (see input_script.h)");
    sub->add_flag("--screenshot-ui", args->screenshot_ui, "the screenshot includes the UI");
    sub->add_flag("--no-ui", args->no_ui, "hide the UI overlay (H toggles)");
    sub->add_flag("--validate", args->validate,
                  "enable the Khronos validation layer; any message is an error");
    sub->add_flag("--verbose", args->verbose, "print the device and timings to stderr");
    add_style_flags(*sub, args->style);
    sub->callback([&run, args] {
        run = [args] {
            return run_view(*args);
        };
    });
}

} // namespace ramus::app
