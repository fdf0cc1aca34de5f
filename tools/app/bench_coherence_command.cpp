// `ramus bench coherence [MESH...] [--frames N] [--orbit DEG] [--size WxH] [--style LIST]
//                        [--v-mode frame|coherent|both] [--v-blend B] [--csv FILE] [--maps DIR]
//                        [--validate]`
// The temporal coherence of V (frame/coherence_metric.h) over an orbit sequence (the frames of
// `ramus render --frames N --orbit DEG`): each consecutive pair's surface pixels reprojected
// through depth and the two cameras, |ΔV| relative to the mesh's mean vessel radius r̄ (mean, 95th
// percentile, share of jumps above r̄/2), per V mode, with the mode's frame time (pipelined,
// wall and GPU). MESH is a mesh file (parameterized as `ramus param`) or `demo` (the default).
#include "tools/app/commands.h"

#include "engine/core/error.h"
#include "engine/core/png_io.h"
#include "engine/vulkan/context.h"
#include "passes/frame/coherence_metric.h"
#include "passes/frame/frame_renderer.h"
#include "passes/frame/scene_mesh.h"
#include "passes/frame/style_settings.h"
#include "tools/app/bench_mesh.h"
#include "tools/app/cli_options.h"
#include "tools/app/output_files.h"
#include "tools/app/progress_line.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ramus::app {
namespace {

using namespace ramus::frame;

struct Options {
    std::vector<std::string> meshes;
    int frames = 60;
    double orbit = 30.0;
    std::string size = "1024x768";
    std::string style = "hatching";
    std::string v_mode = "both";
    std::string v_blend; ///< empty: the style's default
    std::string csv;
    std::string maps; ///< folder of |dV| maps (PNG per mesh and mode)
    std::string up = "y";
    std::string camera;
    bool validate = false;
};

struct Row {
    std::string label, mode;
    CoherenceStats stats;
    double wall_ms = 0.0, gpu_ms = 0.0; // means over the frames after the first
};

namespace fs = std::filesystem;

// |dV| / r̄ of one frame pair as a PNG: white 0 to black at kMapTop, red where it jumps (above
// the meter's jump threshold); surface pixels without a match light grey, the background white.
constexpr float kMapTop = 0.1f;
void write_dv_map(const fs::path& path, const SurfaceSample& s, const std::vector<float>& dv,
                  double jump) {
    std::vector<std::uint8_t> rgb(3 * dv.size(), 255);
    for (std::size_t i = 0; i < dv.size(); ++i) {
        std::uint8_t* p = &rgb[3 * i];
        if (std::isnan(dv[i])) {
            if (s.depth[i] > 0.0f) {
                p[0] = p[1] = p[2] = 215;
            }
        } else if (dv[i] > jump) {
            p[0] = 220;
            p[1] = p[2] = 0;
        } else {
            p[0] = p[1] = p[2] = std::uint8_t(255.0f * (1.0f - std::min(dv[i] / kMapTop, 1.0f)));
        }
    }
    std::error_code ec;
    fs::create_directories(path.parent_path(), ec);
    engine::write_png(path, s.width, s.height, 3, rgb);
}

Row measure(FrameRenderer& renderer, const engine::GpuMesh& gpu, const BenchMesh& m,
            const std::vector<float>& scalar, const StyleSettings& style, ImageSize size,
            const Options& opt, const std::string& mode, ProgressLine& progress) {
    FrameOptions base = m.options;
    base.width = size.width;
    base.height = size.height;
    base.surface_sample = true;
    CoherenceOptions co;
    co.radius = base.vessel_radius > 0.0 ? base.vessel_radius : renderer.measure(gpu).radius;
    CoherenceMeter meter(co);
    std::optional<SurfaceSample> previous;
    std::vector<float> map;
    const int map_pair = opt.frames / 2; // the pair (map_pair - 1, map_pair)
    Row row;
    row.label = m.label;
    row.mode = mode;
    const engine::OrbitCameraSpec start = engine::with_framed_distance(
        base.camera, gpu.bounds(), float(size.width) / float(size.height));
    const auto submit = [&](int i) {
        FrameOptions o = base;
        o.camera = engine::orbit_frame(start, float(opt.orbit), i, opt.frames);
        return renderer.submit_styled(gpu, scalar, o, style);
    };
    render_pipelined(renderer, opt.frames, submit, [&](int i, RenderedFrame& frame) {
        if (previous) {
            const bool keep = !opt.maps.empty() && i == map_pair;
            meter.add(*previous, *frame.surface, keep ? &map : nullptr);
            if (keep) {
                write_dv_map(fs::path(opt.maps) / (m.label + "." + mode + ".png"), *previous, map,
                             co.jump);
            }
        }
        previous = std::move(frame.surface);
        if (i > 0) {
            row.wall_ms += frame.wall_ms / double(opt.frames - 1);
            row.gpu_ms += frame.gpu_ms / double(opt.frames - 1);
        }
        progress.update(m.label + " " + mode + " frame " + std::to_string(i + 1), 0.0);
    });
    row.stats = meter.stats();
    return row;
}

int run_bench_coherence(const Options& opt) {
    const ImageSize size = parse_image_size(opt.size);
    if (opt.frames < 2 || opt.frames > 10000) {
        throw std::invalid_argument("--frames must be within 2..10000");
    }
    if (!std::isfinite(opt.orbit) || std::abs(opt.orbit) > 36000.0) {
        throw std::invalid_argument("--orbit must be a finite angle within ±36000 degrees");
    }
    std::vector<std::string> modes;
    if (opt.v_mode == "both") {
        modes = {"frame", "coherent"};
    } else if (opt.v_mode == "frame" || opt.v_mode == "coherent") {
        modes = {opt.v_mode};
    } else {
        throw std::invalid_argument("--v-mode must be frame, coherent or both");
    }
    std::vector<StyleSettings> styles;
    for (const std::string& mode : modes) {
        styles.push_back(make_style_settings(
            {}, {{"style", opt.style}, {"v-mode", mode}, {"v-blend", opt.v_blend}}));
    }
    parse_up_axis(opt.up);
    const std::vector<std::string> specs =
        opt.meshes.empty() ? std::vector<std::string>{"demo"} : opt.meshes;
    OutputFiles outputs;
    std::ofstream csv;
    if (!opt.csv.empty()) {
        csv.open(outputs.stage(opt.csv));
        csv << "mesh,mode,frames,orbit_deg,width,height,pairs,matched_pixels,mean_dv,p95_dv,"
               "jump_share,wall_ms,gpu_ms\n";
    }
    engine::Context context(engine::ContextConfig{}.validation(opt.validate));
    std::printf("V coherence over %d frames orbiting %.3g deg at %ux%u (|dV| / mean vessel "
                "radius; jumps > 0.5)\n",
                opt.frames, opt.orbit, size.width, size.height);
    std::printf("%-28s %-9s %10s %8s %8s %8s %9s %9s\n", "mesh", "v-mode", "matched", "mean", "p95",
                "jumps", "wall ms", "gpu ms");
    ProgressLine progress("bench coherence");
    for (const std::string& spec : specs) {
        const BenchMesh m = load_bench_mesh(spec, opt.up, opt.camera);
        const engine::GpuMesh gpu = upload_mesh(context, m.mesh);
        FrameRenderer renderer(context);
        for (std::size_t k = 0; k < modes.size(); ++k) {
            const std::vector<float> scalar =
                m.scalar.empty() ? resolve_vertex_scalar(m.mesh, style_scalar_spec(styles[k]))
                                 : m.scalar;
            const Row row =
                measure(renderer, gpu, m, scalar, styles[k], size, opt, modes[k], progress);
            const CoherenceStats& s = row.stats;
            const double matched = s.candidates > 0 ? double(s.pixels) / double(s.candidates) : 0.0;
            progress.finish();
            std::printf("%-28s %-9s %9.1f%% %8.4f %8.4f %7.3f%% %9.2f %9.2f\n", row.label.c_str(),
                        row.mode.c_str(), 100.0 * matched, s.mean, s.p95, 100.0 * s.jump_share,
                        row.wall_ms, row.gpu_ms);
            if (csv.is_open()) {
                csv << row.label << ',' << row.mode << ',' << opt.frames << ',' << opt.orbit << ','
                    << size.width << ',' << size.height << ',' << s.frame_pairs << ',' << s.pixels
                    << ',' << s.mean << ',' << s.p95 << ',' << s.jump_share << ',' << row.wall_ms
                    << ',' << row.gpu_ms << '\n';
            }
        }
        renderer.wait_idle();
    }
    if (csv.is_open() && !csv.flush()) {
        throw engine::Error("cannot write " + opt.csv);
    }
    outputs.commit();
    if (opt.validate && context.validation_message_count() > 0) {
        throw engine::VulkanError(std::to_string(context.validation_message_count()) +
                                  " Vulkan validation messages");
    }
    return 0;
}

} // namespace

void add_bench_coherence_command(CLI::App& bench, CommandRun& run) {
    auto opt = std::make_shared<Options>();
    CLI::App* sub = bench.add_subcommand(
        "coherence",
        "temporal coherence of V over an orbit: |dV| of surface points between frames");
    sub->add_option("meshes", opt->meshes, "mesh files or demo (default: demo)");
    sub->add_option("--frames", opt->frames, "frames of the orbit (default 60)");
    sub->add_option("--orbit", opt->orbit, "orbit in degrees over the sequence (default 30)");
    sub->add_option("--size", opt->size, "frame size WIDTHxHEIGHT (default 1024x768)");
    sub->add_option("--style", opt->style, "styles of the frame (default hatching)");
    sub->add_option("--v-mode", opt->v_mode, "frame, coherent or both (default both)");
    sub->add_option(
        "--v-blend", opt->v_blend,
        "coherent V's share of the per-frame V per moving frame (default: the style's)");
    sub->add_option("--csv", opt->csv, "write the rows as CSV");
    sub->add_option("--maps", opt->maps,
                    "write the middle frame pair's |dV| per pixel into DIR/<mesh>.<mode>.png "
                    "(white 0, black >= 0.1 r̄, red jumps > 0.5 r̄, grey unmatched)");
    sub->add_option("--up", opt->up, "world axis up on screen for mesh files: y or z");
    sub->add_option("--camera", opt->camera, "start camera azimuth,elevation[,distance]");
    sub->add_flag("--validate", opt->validate, "Khronos validation layer; any message fails");
    sub->callback([&run, opt] {
        run = [opt] {
            return run_bench_coherence(*opt);
        };
    });
}

} // namespace ramus::app
