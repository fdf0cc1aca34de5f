// `ramus bench jfa` — GPU timing of the screen-space V (depth-aware JFA + V resolve) over a list
// of resolutions, in two modes:
//   full:    the paper's setting: every pixel, all ceil(log2(max(w, h))) steps, exact depth filter
//   default: the engine's mode: steps capped by the largest distance the frame needs (widest
//            tube half-width on screen, glow radius) and work limited to the bounding rectangle
//            of the surface plus the glow radius
// GPU timestamps around the JFA step dispatches (gpu_ms) and around the whole V computation
// (seed init + steps + V resolve: v_ms); median/min over --runs runs after warm-up. The project's
// CPU exact EDT (Felzenszwalb-Huttenlocher) runs on the same seed image for the JFA/EDT ratio.
// Scene: the built-in demo vessel tree (geometry::make_demo_vessel_tree) framed as `ramus demo`
// frames it, rasterised by the frame's own mask/depth and contour passes at each size (the
// contour quads at least 1.2 px wide, as `ramus render`); `--scene tubes` gives the former
// synthetic tube scene (engine/image/tube_scene.h). The default mode's cap is the widest tube's
// half-width on screen (largest radius over the pixel size at the nearest depth) and the glow
// radius (`--glow`, default: the styles' automatic radius, 3.8 r̄ at the camera distance).
#include "engine/graph/render_graph.h"
#include "engine/image/exact_edt.h"
#include "engine/image/tube_scene.h"
#include "engine/vulkan/context.h"
#include "engine/vulkan/graph_backend.h"
#include "engine/vulkan/image.h"
#include "engine/vulkan/timestamps.h"
#include "engine/vulkan/transfer.h"
#include "geometry/shapes/tube_tree.h"
#include "passes/contour_pass.h"
#include "passes/frame/demo_scene.h"
#include "passes/frame/illustrative_frame.h"
#include "passes/frame/scene_mesh.h"
#include "passes/jfa_pass.h"
#include "passes/mask_depth_pass.h"
#include "passes/v_resolve_pass.h"
#include "tools/app/commands.h"
#include "tools/app/output_files.h"
#include "tools/app/svg_plot.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace ramus::app {
namespace {

struct Options {
    std::string sizes = "640x480,1024x768,1920x1080,2560x1440,3840x2160";
    std::string modes = "full,default";
    std::string csv;
    std::string plot;
    int runs = 7;
    int warmup = 2;
    float glow_px = 0.0f; ///< 0: automatic (default_glow_radius_px)
    unsigned extra = 0;
    std::string scene = "tree";
};

/// One frame's JFA input: mask bytes (0 background, 128 surface, 255 contour), linear depth
/// (contour pixels at the contour's depth), the depth reference, the pixel scale and the default
/// mode's cap inputs.
struct BenchScene {
    std::vector<std::uint8_t> mask;
    std::vector<float> depth;
    float depth_ref = 1.0f;
    passes::PixelScale scale{};
    float widest_px = 0.0f;
    float glow_px = 0.0f;
};

/// The demo tree rendered by the frame's raster and contour passes, read back.
BenchScene tree_scene(engine::Context& ctx, engine::VulkanGraphBackend& backend,
                      frame::FrameKernels& kernels, const engine::GpuMesh& mesh, double max_radius,
                      double vessel_radius, std::uint32_t w, std::uint32_t h) {
    const frame::FrameOptions options = frame::demo_frame_options(w, h);
    const engine::CameraMatrices camera =
        engine::orbit_camera(options.camera, mesh.bounds(), float(w) / float(h));
    BenchScene scene;
    scene.depth_ref = camera.distance;
    scene.scale = passes::perspective_pixel_scale(2.0f * std::atan(camera.tan_half_fov_y), h);
    const float pixel_world = scene.scale.scale * camera.distance;
    const float nearest = std::max(camera.distance - mesh.bounds().radius(), 1e-3f);
    scene.widest_px = float(max_radius) / (scene.scale.scale * nearest);
    scene.glow_px = frame::default_glow_radius_px(vessel_radius, pixel_world, h);
    const VkExtent2D extent{w, h};
    const std::size_t n = std::size_t(w) * h;
    engine::Buffer mask_rb(ctx, n, VK_BUFFER_USAGE_TRANSFER_DST_BIT, engine::MemoryUsage::Readback);
    engine::Buffer depth_rb(ctx, 4 * n, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                            engine::MemoryUsage::Readback);
    engine::RenderGraph graph(backend);
    // The frame's own geometry steps (mask/depth raster, contour quads), as `ramus render`
    // declares them: contour quads 1.2 px wide at every depth.
    frame::FrameScene fs;
    fs.mesh = &mesh;
    fs.vessel_radius = vessel_radius;
    frame::FrameView view;
    view.extent = {w, h};
    view.camera = camera;
    frame::ResolvedStyle style;
    style.contour_extrusion = 1.2f * pixel_world;
    style.min_extrusion_px = 1.2f;
    const passes::ContourOutputs co =
        frame::add_frame_geometry(graph, kernels, fs, view, style).contour;
    auto import = [&](const char* name, engine::Buffer& b) {
        engine::ImportedBuffer ib{};
        ib.buffer = b.handle();
        ib.size = b.size();
        ib.final.stages = VK_PIPELINE_STAGE_2_HOST_BIT;
        ib.final.access = VK_ACCESS_2_HOST_READ_BIT;
        return graph.import_buffer(name, ib);
    };
    engine::BufferHandle mh = import("rb.mask", mask_rb), dh = import("rb.depth", depth_rb);
    graph.add_pass(
        "readback", engine::PassKind::Transfer,
        [&](engine::PassBuilder& b) {
            b.read(co.mask, engine::Access::TransferSrc);
            b.read(co.v_depth, engine::Access::TransferSrc);
            mh = b.write(mh, engine::Access::TransferDst);
            dh = b.write(dh, engine::Access::TransferDst);
        },
        [&, mask = co.mask, depth = co.v_depth](engine::PassContext& c) {
            engine::cmd_copy_image_to_buffer(c.command_buffer(), c.image(mask),
                                             VK_IMAGE_ASPECT_COLOR_BIT, extent, c.buffer(mh));
            engine::cmd_copy_image_to_buffer(c.command_buffer(), c.image(depth),
                                             VK_IMAGE_ASPECT_COLOR_BIT, extent, c.buffer(dh));
        });
    graph.compile(extent);
    ctx.submit_once([&](VkCommandBuffer cmd) { graph.execute(cmd); });
    scene.mask.resize(n);
    scene.depth.resize(n);
    std::memcpy(scene.mask.data(), mask_rb.mapped(), n);
    std::memcpy(scene.depth.data(), depth_rb.mapped(), 4 * n);
    for (std::uint8_t& m : scene.mask) {
        m = m >= 192 ? 255 : (m >= 64 ? 128 : 0);
    }
    return scene;
}

struct Size {
    std::uint32_t w = 0, h = 0;
};

std::vector<Size> parse_sizes(const std::string& text) {
    std::vector<Size> out;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) {
        unsigned w = 0, h = 0;
        char x = 0;
        std::istringstream is(item);
        if (!(is >> w >> x >> h) || (x != 'x' && x != 'X') || !is.eof() || w < 16 || h < 16 ||
            w > 8192 || h > 8192) {
            throw std::invalid_argument("--sizes: '" + item +
                                        "' is not WxH with 16 <= W, H <= 8192");
        }
        out.push_back({w, h});
    }
    if (out.empty()) {
        throw std::invalid_argument("--sizes: no size given");
    }
    return out;
}

std::vector<std::string> parse_modes(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream ss(text);
    std::string m;
    while (std::getline(ss, m, ',')) {
        if (m != "full" && m != "default" && m != "full-b1") {
            throw std::invalid_argument("--modes: unknown mode '" + m +
                                        "' (full, default, full-b1)");
        }
        out.push_back(m);
    }
    if (out.empty()) {
        throw std::invalid_argument("--modes: no mode given");
    }
    return out;
}

/// CPU time (all threads: lavapipe's workers included) of this process, ms. On a loaded shared
/// machine it stays close to the work done, where wall and GPU times stretch with the load.
double process_cpu_ms() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return (u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 +
           (u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-3;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// Timestamps around the JFA steps and around init..resolve, hooked into graph execution.
class VTimer final : public engine::PassTimer {
public:
    VTimer(engine::TimestampQueries& q, std::string last_step)
        : q_(q), last_(std::move(last_step)) {}
    void begin_pass(VkCommandBuffer cmd, std::uint32_t, std::string_view name) override {
        if (name == "jfa.init") {
            v_ = q_.begin(cmd, "v");
        } else if (name.starts_with("jfa.step") && jfa_ == kNone) {
            jfa_ = q_.begin(cmd, "jfa");
        }
    }
    void end_pass(VkCommandBuffer cmd, std::uint32_t, std::string_view name) override {
        if (name.starts_with(last_)) {
            q_.end(cmd, jfa_);
        } else if (name == "v.resolve") {
            q_.end(cmd, v_);
        }
    }
    void reset() { v_ = jfa_ = kNone; }

private:
    static constexpr std::uint32_t kNone = ~0u;
    engine::TimestampQueries& q_;
    std::string last_;
    std::uint32_t v_ = kNone, jfa_ = kNone;
};

struct Row {
    Size size;
    std::string mode;
    std::uint32_t passes = 0;
    double gpu_median = 0, gpu_min = 0, wall_median = 0, v_median = 0, edt_ms = 0;
    double transient_mb = 0;
    double cpu_median = 0;
};

int run_bench(const Options& opt) {
    const std::vector<Size> sizes = parse_sizes(opt.sizes);
    const std::vector<std::string> modes = parse_modes(opt.modes);
    if (opt.runs < 7) {
        throw std::invalid_argument("--runs must be at least 7");
    }
    if (opt.extra > 2) {
        throw std::invalid_argument("--extra must be 0, 1 or 2");
    }
    if (!(opt.glow_px >= 0.0f) || opt.glow_px > 4096.0f) {
        throw std::invalid_argument("--glow must be in [0, 4096] pixels (0: automatic)");
    }
    if (opt.scene != "tree" && opt.scene != "tubes") {
        throw std::invalid_argument("--scene must be tree or tubes");
    }
    engine::Context ctx;
    engine::VulkanGraphBackend backend(ctx);
    passes::JfaKernels jfa(ctx);
    passes::VResolveKernels vres(ctx);
    engine::TimestampQueries queries(ctx, 4);
    const std::string device = ctx.device_name();
    std::fprintf(stderr, "device: %s\n", device.c_str());
    const geometry::TubeTree tree = geometry::make_demo_vessel_tree();
    double max_radius = 0.0;
    for (const geometry::TubeSegment& seg : tree.segments) {
        for (double r : seg.radii) {
            max_radius = std::max(max_radius, r);
        }
    }
    const double vessel_radius = geometry::measure_mesh(tree.mesh.V, tree.mesh.F).radius;
    const engine::GpuMesh tree_mesh = frame::upload_mesh(ctx, tree.mesh);
    frame::FrameKernels frame_kernels(ctx);
    std::fprintf(stderr, "scene: %s\n",
                 opt.scene == "tree" ? "built-in demo tree (ramus demo framing)"
                                     : "synthetic tubes (engine/image/tube_scene.h)");
    std::printf("%-10s %-8s %6s %10s %10s %10s %10s %10s %9s %8s %10s\n", "size", "mode", "passes",
                "jfa_med", "jfa_min", "v_med", "wall_med", "cpu_med", "edt_ms", "jfa/edt",
                "transient");

    std::vector<Row> rows;
    const float fovy = 40.0f * 3.14159265f / 180.0f;
    const float scene_depth = 10.0f;
    for (const Size sz : sizes) {
        const int w = int(sz.w), h = int(sz.h);
        BenchScene scene;
        if (opt.scene == "tree") {
            scene = tree_scene(ctx, backend, frame_kernels, tree_mesh, max_radius, vessel_radius,
                               sz.w, sz.h);
        } else {
            const auto tubes = engine::image::demo_tubes(w, h);
            scene.scale = passes::perspective_pixel_scale(fovy, sz.h);
            scene.depth_ref = scene_depth;
            const engine::image::TubeScene ts =
                engine::image::rasterize_tubes(w, h, tubes, scene.scale.scale * scene_depth);
            scene.mask = ts.mask;
            scene.depth = ts.depth;
            for (const auto& t : tubes) {
                scene.widest_px = std::max(scene.widest_px, t.radius_px);
            }
            scene.glow_px = 24.0f;
        }
        const passes::PixelScale scale = scene.scale;
        const float glow_px = opt.glow_px > 0.0f ? opt.glow_px : scene.glow_px;
        // CPU exact EDT on the same seeds (contour pixels).
        std::vector<std::uint8_t> seeds(scene.mask.size());
        int x0 = w, y0 = h, x1 = -1, y1 = -1;
        for (std::size_t i = 0; i < seeds.size(); ++i) {
            seeds[i] = scene.mask[i] == 255;
            if (scene.mask[i] != 0) {
                const int x = int(i % w), y = int(i / w);
                x0 = std::min(x0, x);
                y0 = std::min(y0, y);
                x1 = std::max(x1, x);
                y1 = std::max(y1, y);
            }
        }
        std::vector<double> edt_runs;
        for (int r = 0; r < 3; ++r) {
            const auto t0 = std::chrono::steady_clock::now();
            const auto edt = engine::image::exact_edt(w, h, seeds);
            edt_runs.push_back(
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                    .count());
        }
        const double edt_ms = median(edt_runs);

        const VkExtent2D extent{sz.w, sz.h};
        engine::Image mask_img(ctx, {VK_FORMAT_R8_UNORM, extent,
                                     VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT});
        engine::Image depth_img(ctx,
                                {VK_FORMAT_R32_SFLOAT, extent,
                                 VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT});
        engine::upload_image(ctx, mask_img, std::as_bytes(std::span(scene.mask)),
                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        engine::upload_image(ctx, depth_img, std::as_bytes(std::span(scene.depth)),
                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);

        for (const std::string& mode : modes) {
            passes::JfaParams p;
            p.extent = extent;
            p.depth_ref = scene.depth_ref;
            p.extra_passes = opt.extra;
            if (mode == "full-b1") {
                p.max_block = 1; // register blocking off, for comparison
            }
            if (mode == "default" && x1 >= 0) {
                const int g = int(std::ceil(glow_px));
                p.max_distance_px = std::uint32_t(std::max(std::ceil(scene.widest_px), float(g)));
                const int rx0 = std::max(0, x0 - g), ry0 = std::max(0, y0 - g);
                const int rx1 = std::min(w - 1, x1 + g), ry1 = std::min(h - 1, y1 + g);
                p.region = {rx0, ry0, std::uint32_t(rx1 - rx0 + 1), std::uint32_t(ry1 - ry0 + 1)};
            }
            engine::RenderGraph graph(backend);
            const engine::ResourceState sampled{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                                VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                                                VK_ACCESS_2_NONE};
            auto import = [&](const char* name, engine::Image& img) {
                engine::ImportedImage ii;
                ii.image = img.handle();
                ii.view = img.view();
                ii.format = img.format();
                ii.extent = extent;
                ii.initial = sampled;
                ii.final = sampled;
                return graph.import_image(name, ii);
            };
            const auto mask_h = import("mask", mask_img);
            const auto depth_h = import("depth", depth_img);
            const passes::JfaOutputs jo = passes::add_jfa_pass(graph, jfa, p, {mask_h, depth_h});
            const passes::VResolveOutputs vo = passes::add_v_resolve_pass(
                graph, vres, {extent, scale, jo.key_depth_ref, jo.key_exponent},
                {jo.seeds, jo.keys});
            graph.add_pass("v.consumer", engine::PassKind::Compute,
                           [&](engine::PassBuilder& b) {
                               b.read(vo.v, engine::Access::StorageRead);
                               b.side_effect();
                           },
                           {});
            graph.compile(extent);
            VTimer timer(queries, "jfa.step" + std::to_string(jo.steps - 1) + ".");
            std::vector<double> gpu, vms, wall, cpu;
            for (int r = 0; r < opt.warmup + opt.runs; ++r) {
                queries.reset();
                timer.reset();
                const auto t0 = std::chrono::steady_clock::now();
                const double c0 = process_cpu_ms();
                ctx.submit_once([&](VkCommandBuffer cmd) { graph.execute(cmd, &timer); });
                const double cpu_ms = process_cpu_ms() - c0;
                const double wall_ms =
                    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                        .count();
                const auto res = queries.results();
                if (r < opt.warmup || res.size() < 2) {
                    continue;
                }
                vms.push_back(res[0].gpu_ms);
                gpu.push_back(res[1].gpu_ms);
                wall.push_back(wall_ms);
                cpu.push_back(cpu_ms);
            }
            Row row;
            row.size = sz;
            row.mode = mode;
            row.passes = jo.steps;
            row.gpu_median = median(gpu);
            row.gpu_min = *std::min_element(gpu.begin(), gpu.end());
            row.wall_median = median(wall);
            row.v_median = median(vms);
            row.edt_ms = edt_ms;
            row.transient_mb = double(graph.transient_memory_bytes()) / 1e6;
            row.cpu_median = median(cpu);
            rows.push_back(row);
            std::printf(
                "%4ux%-5u %-8s %6u %10.2f %10.2f %10.2f %10.2f %10.2f %9.2f %8.2f %7.1f MB\n", sz.w,
                sz.h, mode.c_str(), row.passes, row.gpu_median, row.gpu_min, row.v_median,
                row.wall_median, row.cpu_median, row.edt_ms, row.gpu_median / row.edt_ms,
                row.transient_mb);
            std::fflush(stdout);
        }
    }

    OutputFiles outputs; // both files or neither
    if (!opt.csv.empty()) {
        std::ofstream csv(outputs.stage(opt.csv));
        csv << "width,height,passes,gpu_ms_median,gpu_ms_min,wall_ms_median,device,mode,v_ms,"
               "edt_ms,jfa_over_edt,transient_mb,cpu_ms_median\n";
        for (const Row& r : rows) {
            char buf[512];
            std::snprintf(buf, sizeof buf,
                          "%u,%u,%u,%.3f,%.3f,%.3f,\"%s\",%s,%.3f,%.3f,%.3f,%.2f,%.3f\n", r.size.w,
                          r.size.h, r.passes, r.gpu_median, r.gpu_min, r.wall_median,
                          device.c_str(), r.mode.c_str(), r.v_median, r.edt_ms,
                          r.gpu_median / r.edt_ms, r.transient_mb, r.cpu_median);
            csv << buf;
        }
        if (!csv) {
            throw std::runtime_error("cannot write " + opt.csv);
        }
    }
    if (!opt.plot.empty()) {
        SvgPlot plot;
        plot.title = "JFA (GPU timestamps, median) on " + device;
        plot.x_label = "megapixels";
        plot.y_label = "ms";
        for (const std::string& mode : modes) {
            PlotSeries s{"JFA " + mode, {}};
            PlotSeries v{"V total " + mode, {}};
            for (const Row& r : rows) {
                if (r.mode == mode) {
                    const double mp = double(r.size.w) * r.size.h / 1e6;
                    s.points.push_back({mp, r.gpu_median});
                    v.points.push_back({mp, r.v_median});
                }
            }
            plot.series.push_back(s);
            plot.series.push_back(v);
        }
        PlotSeries edt{"CPU exact EDT", {}};
        for (const Row& r : rows) {
            if (r.mode == modes.front()) {
                edt.points.push_back({double(r.size.w) * r.size.h / 1e6, r.edt_ms});
            }
        }
        plot.series.push_back(edt);
        plot.references.push_back({"paper GTX 1070, 1024x768: 3.5 ms", {1024.0 * 768 / 1e6, 3.5}});
        plot.references.push_back({"paper GTX 1070, 1920x1080: 9 ms", {1920.0 * 1080 / 1e6, 9.0}});
        write_svg(outputs.stage(opt.plot), plot);
    }
    outputs.commit();
    return 0;
}

} // namespace

void add_bench_jfa_command(CLI::App& bench, CommandRun& run) {
    auto opt = std::make_shared<Options>();
    CLI::App* sub = bench.add_subcommand(
        "jfa", "time the depth-aware JFA and V resolve per resolution (GPU timestamps)");
    sub->add_option("--sizes", opt->sizes, "comma-separated WxH list")->capture_default_str();
    sub->add_option("--modes", opt->modes,
                    "full (paper: all pixels, all steps), default (capped, "
                    "region-limited); full-b1: full without register "
                    "blocking")
        ->capture_default_str();
    sub->add_option("--csv", opt->csv, "write the rows as CSV");
    sub->add_option("--plot", opt->plot, "write an SVG plot (ms against megapixels)");
    sub->add_option("--runs", opt->runs, "timed runs per row (>= 7), after warm-up")
        ->capture_default_str();
    sub->add_option("--warmup", opt->warmup, "untimed runs first")->capture_default_str();
    sub->add_option("--glow", opt->glow_px,
                    "glow radius in pixels (default mode's background range; 0: the styles' "
                    "automatic radius)")
        ->capture_default_str();
    sub->add_option("--scene", opt->scene,
                    "tree (the built-in demo tree, framed as ramus demo) or tubes (synthetic)")
        ->capture_default_str();
    sub->add_option("--extra", opt->extra, "JFA+k extra passes (0, 1, 2)")->capture_default_str();
    sub->callback([&run, opt] {
        run = [opt] {
            return run_bench(*opt);
        };
    });
}

} // namespace ramus::app
