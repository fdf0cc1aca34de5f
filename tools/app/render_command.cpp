// `ramus render MESH --out FILE.png|DIR [--size WxH] [--camera az,el[,dist]] [--attribute NAME]
//               [--frames N --orbit DEG]
//               [--verbose] [--validate] [--graph FILE.dot]
//               [--style a,b,... --style-file F --shading blinn|none --texture FILE
//                --scalar NAME|FILE --KEY VALUE ...] [--features auto|FILE.ply --marker-size PX]`
// Headless: reads the mesh, renders the frame on the Vulkan device and writes the PNG. With any
// style option the full illustrative frame (passes/frame/illustrative_frame.h) is rendered, else
// the plain headlight-shaded frame. --features marks end-points, branch points and the root over
// the frame (passes/frame/feature_markers.h): `auto` runs the `ramus param` pipeline (root
// detection, U, U features) on the mesh and renders the cleaned mesh it computed on; FILE.ply is a
// PLY with `feature` flags (the --out of ramus param), whose marked vertices are drawn at their
// positions.
#include "tools/app/commands.h"
#include "tools/app/output_files.h"

#include "engine/core/error.h"
#include "engine/vulkan/context.h"
#include "geometry/io/read_mesh.h"
#include "passes/frame/feature_markers.h"
#include "passes/frame/frame_renderer.h"
#include "passes/frame/scene_mesh.h"
#include "tools/app/cli_options.h"
#include "tools/app/param_report.h"
#include "tools/app/progress_line.h"
#include "tools/app/repeat_timings.h"
#include "tools/app/style_flags.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace ramus::app {
namespace {

using namespace ramus::frame;

struct RenderArgs {
    std::string mesh;
    std::string out;
    std::string size = "1280x720";
    std::string camera;
    std::string attribute;
    std::string graph;
    std::string dump;
    std::string up = "y";
    std::string features;
    double marker_size = 0.0;
    int repeat = 1;
    int frames = 0;
    double orbit = 0.0;
    bool verbose = false;
    bool validate = false;
    StyleFlags style;
};

bool wants_style(const StyleFlags& flags) {
    if (!flags.style_file.empty()) {
        return true;
    }
    for (const auto& [key, value] : flags.values) {
        if (!value.empty()) {
            return true;
        }
    }
    return false;
}

// `--frames N --orbit DEG`: N frames orbiting the camera (engine::orbit_frame), written as
// OUT/frame_NNN.png as they are taken (two in flight), each with its dump folder
// DUMP/frame_NNN/ under --dump, and one progress line on a terminal.
void render_sequence(const RenderArgs& args, FrameRenderer& renderer,
                     const engine::GpuMesh& gpu_mesh, const std::vector<float>& scalar,
                     const FrameOptions& options, const StyleSettings& style, bool styled,
                     const geometry::Mesh& mesh, const std::vector<FeatureMarker>& markers) {
    const std::filesystem::path out_dir(args.out);
    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    if (ec || !std::filesystem::is_directory(out_dir)) {
        throw engine::Error("cannot create the sequence folder " + args.out);
    }
    const int digits = std::max(3, int(std::to_string(args.frames - 1).size()));
    const auto name = [digits](int i) {
        char text[32];
        std::snprintf(text, sizeof text, "frame_%0*d", digits, i);
        return std::string(text);
    };
    ProgressLine progress("render");
    const engine::OrbitCameraSpec start = engine::with_framed_distance(
        options.camera, gpu_mesh.bounds(), float(options.width) / float(options.height));
    const auto submit = [&](int i) {
        FrameOptions frame_options = options;
        frame_options.camera = engine::orbit_frame(start, float(args.orbit), i, args.frames);
        const std::filesystem::path dump = args.dump.empty()
                                               ? std::filesystem::path{}
                                               : std::filesystem::path(args.dump) / name(i);
        return styled
                   ? renderer.submit_styled(gpu_mesh, scalar, frame_options, style, nullptr, dump)
                   : renderer.submit_shaded(gpu_mesh, frame_options);
    };
    double wall_ms = 0.0, gpu_ms = 0.0;
    render_pipelined(renderer, args.frames, submit, [&](int i, RenderedFrame& frame) {
        if (!args.features.empty()) {
            OverlayOptions overlay;
            overlay.radius_px = args.marker_size;
            draw_feature_overlay(frame, frame.camera, mesh, markers, overlay);
        }
        write_frame_png(out_dir / (name(i) + ".png"), frame);
        wall_ms += frame.wall_ms;
        gpu_ms += frame.gpu_ms;
        progress.update("frame " + std::to_string(i + 1) + "/" + std::to_string(args.frames),
                        double(i + 1) / double(args.frames));
    });
    progress.finish();
    if (args.verbose) {
        std::fprintf(stderr, "ramus: %d frames %ux%u, mean %.2f ms (wall), %.2f ms (gpu)\n",
                     args.frames, options.width, options.height, wall_ms / args.frames,
                     gpu_ms / args.frames);
    }
    std::printf("%s\n", args.out.c_str());
}

int run_render(const RenderArgs& args) {
    // Cheap argument checks first, so bad input fails before any device work.
    FrameOptions options;
    const ImageSize size = parse_image_size(args.size);
    options.width = size.width;
    options.height = size.height;
    if (!args.camera.empty()) {
        options.camera = parse_camera(args.camera);
    }
    options.camera.up = parse_up_axis(args.up);
    const bool styled = wants_style(args.style) || !args.dump.empty();
    const StyleSettings style = styled ? resolve_style_options(args.style) : StyleSettings{};
    if (args.frames < 0 || args.frames > 100000) {
        throw std::invalid_argument("--frames must be within 0..100000");
    }
    if (!std::isfinite(args.orbit) || std::abs(args.orbit) > 36000.0) {
        throw std::invalid_argument("--orbit must be a finite angle within ±36000 degrees");
    }
    if (args.frames == 0 && args.orbit != 0.0) {
        throw std::invalid_argument("--orbit needs --frames N");
    }
    if (args.frames > 0 && (args.repeat != 1 || !args.graph.empty())) {
        throw std::invalid_argument(
            "--frames renders a sequence: --repeat and --graph do not apply");
    }
    if (!(args.marker_size >= 0.0 && args.marker_size <= 200.0)) {
        throw std::invalid_argument("--marker-size must be within 0..200 pixels");
    }
    geometry::Mesh mesh;
    std::vector<FeatureMarker> markers;
    if (args.features == "auto") {
        // The param pipeline: cleaned mesh, roots, root-detection end-points, U features.
        ParamRequest request;
        request.mesh = args.mesh;
        request.components = geometry::ComponentSelection::all;
        request.reusable = false;
        ParamResult result = run_param(request);
        markers = markers_from_param(result.mesh, result.param);
        if (args.verbose) {
            const geometry::ParameterizeTimings& t = result.param.timings;
            std::fprintf(stderr,
                         "ramus: features: %zu root(s), %zu end-points (sphere test), %zu "
                         "end-points and %zu branch points (U); ms: contraction %.1f sphere test "
                         "%.1f root curvature %.1f features %.1f total %.1f\n",
                         result.param.roots.size(), result.param.endpoints.size(),
                         result.param.feature_endpoints.size(), result.param.branch_points.size(),
                         t.contraction, t.sphere_test, t.root_curvature, t.features,
                         result.total_ms);
        }
        mesh = std::move(result.mesh);
        mesh.vertex_fields["u"] = result.param.U;
        mesh.vertex_fields[geometry::kBranchField] = result.tree.branch.cast<double>();
    } else {
        mesh = geometry::read_mesh(args.mesh);
        if (!args.features.empty()) {
            markers = markers_from_feature_field(
                args.features == args.mesh ? mesh : geometry::read_mesh(args.features));
        }
    }
    if (args.verbose) {
        std::fprintf(stderr, "ramus: %s: %lld vertices, %lld triangles\n", args.mesh.c_str(),
                     static_cast<long long>(mesh.vertex_count()),
                     static_cast<long long>(mesh.face_count()));
    }
    if (!args.attribute.empty()) {
        options.shade.colour_by_attribute = true;
    }

    engine::Context context(
        engine::ContextConfig{}.validation(args.validate).print_devices(args.verbose));
    int status = 0;
    {
        const engine::GpuMesh gpu_mesh = upload_mesh(context, mesh, args.attribute);
        const std::vector<float> scalar =
            styled ? resolve_vertex_scalar(mesh, style_scalar_spec(style)) : std::vector<float>{};
        FrameRenderer renderer(context);
        if (args.repeat < 1 || args.repeat > 1000) {
            throw std::invalid_argument("--repeat must be within 1..1000");
        }
        if (args.frames > 0) {
            render_sequence(args, renderer, gpu_mesh, scalar, options, style, styled, mesh,
                            markers);
            if (args.validate && context.validation_message_count() > 0) {
                throw engine::VulkanError(std::to_string(context.validation_message_count()) +
                                          " Vulkan validation messages");
            }
            return 0;
        }
        RenderedFrame frame;
        std::vector<RenderedFrame> repeats;
        // With --repeat, one extra warm-up frame (pipeline compilation on lavapipe) is left out,
        // and the frames are pipelined (frame::render_pipelined: wall = completion interval).
        const int renders = args.repeat > 1 ? args.repeat + 1 : 1;
        const auto submit = [&](int i) {
            return styled ? renderer.submit_styled(gpu_mesh, scalar, options, style, nullptr,
                                                   i + 1 == renders ? args.dump : "")
                          : renderer.submit_shaded(gpu_mesh, options);
        };
        repeats = render_pipelined(renderer, renders, submit);
        if (args.repeat > 1) {
            repeats.erase(repeats.begin());
            print_repeat_timings(repeats);
        }
        frame = std::move(repeats.back());
        if (!args.features.empty()) {
            const engine::CameraMatrices camera = frame.camera;
            OverlayOptions overlay;
            overlay.radius_px = args.marker_size;
            const OverlayStats st = draw_feature_overlay(frame, camera, mesh, markers, overlay);
            if (args.verbose) {
                std::fprintf(stderr, "ramus: markers: %d visible, %d hidden, %d off screen\n",
                             st.visible, st.hidden, st.off_screen);
            }
        }
        // All outputs or none: a failing --graph leaves no PNG behind. The PNG's folder is
        // created as before; the graph's must exist.
        OutputFiles outputs;
        if (const auto folder = std::filesystem::path(args.out).parent_path(); !folder.empty()) {
            std::error_code ec;
            std::filesystem::create_directories(folder, ec);
        }
        write_frame_png(outputs.stage(args.out), frame);
        if (!args.graph.empty()) {
            std::ofstream dot(outputs.stage(args.graph));
            dot << renderer.graphviz();
            if (!(dot.flush())) {
                throw engine::Error("cannot write " + args.graph);
            }
        }
        outputs.commit();
        if (args.verbose) {
            for (const engine::ScopeTiming& t : frame.gpu_timings) {
                std::fprintf(stderr, "ramus: gpu %-12s %8.2f ms\n", t.name.c_str(), t.gpu_ms);
            }
            std::fprintf(stderr, "ramus: frame %ux%u in %.2f ms (wall), %.2f ms (gpu)\n",
                         frame.width, frame.height, frame.wall_ms, frame.gpu_ms);
            std::fprintf(stderr, "ramus: %zu frames, render graph planned %llu time(s)\n",
                         repeats.size() + (args.repeat > 1 ? 1 : 0),
                         static_cast<unsigned long long>(renderer.plans_built()));
        }
        std::printf("%s\n", args.out.c_str());
    }
    if (args.validate && context.validation_message_count() > 0) {
        throw engine::VulkanError(std::to_string(context.validation_message_count()) +
                                  " Vulkan validation messages");
    }
    return status;
}

} // namespace

void add_render_command(CLI::App& root, CommandRun& run) {
    auto args = std::make_shared<RenderArgs>();
    CLI::App* sub = root.add_subcommand("render", "render a mesh headless into a PNG");
    sub->add_option("mesh", args->mesh, "mesh file (.obj .ply .stl .off .gltf .glb .vtk)")
        ->required();
    sub->add_option("--out", args->out,
                    "output PNG file (with --frames: the folder of frame_NNN.png)")
        ->required();
    sub->add_option("--size", args->size, "image size WIDTHxHEIGHT (default 1280x720)");
    sub->add_option("--camera", args->camera,
                    "orbit camera azimuth,elevation[,distance] (degrees; default 30,20, framed)");
    sub->add_option("--attribute", args->attribute,
                    "colour by this vertex field (e.g. u) with a diverging ramp");
    sub->add_option("--up", args->up, "world axis pointing up on screen: y (default) or z");
    sub->add_option("--graph", args->graph, "write the frame's render graph as Graphviz dot");
    sub->add_option("--repeat", args->repeat,
                    "render N times and print median GPU/wall times (timing; default 1)");
    sub->add_option("--frames", args->frames,
                    "render a sequence of N frames orbiting the camera (--orbit) into the --out "
                    "folder; with --dump, a dump folder per frame (DIR/frame_NNN/)");
    sub->add_option("--orbit", args->orbit,
                    "with --frames: orbit the camera's azimuth by DEG degrees in total (the last "
                    "frame at the full angle)");
    sub->add_flag("--verbose", args->verbose, "print the device, per-pass GPU times");
    sub->add_flag("--validate", args->validate,
                  "enable the Khronos validation layer; any message is an error");
    sub->add_option(
        "--dump", args->dump,
        "write mask.png, depth.pfm, contour_depth.pfm, seed.pfm, v.pfm, u.pfm, position.pfm and "
        "dump.json into DIR (with --frames: DIR/frame_NNN/)");
    sub->add_option("--features", args->features,
                    "mark end-points, branch points and the root: 'auto' (run root detection, U "
                    "and U features) or a PLY with feature flags (ramus param --out)");
    sub->add_option("--marker-size", args->marker_size,
                    "feature marker radius in pixels (default: height/80, at least 4)");
    add_style_flags(*sub, args->style);
    sub->callback([&run, args] {
        run = [args] {
            return run_render(*args);
        };
    });
}

} // namespace ramus::app
