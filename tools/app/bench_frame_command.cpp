// `ramus bench frame [MESH...] [--sizes WxH,...] [--styles LIST;LIST...] [--frames N]
//                    [--csv FILE] [--plot FILE.svg] [--up y|z] [--camera az,el[,dist]]
//                    [--in-flight 1|2] [--validate]`
// Times the whole illustrative frame (passes/frame/frame_renderer.h) per (mesh, size, style):
// one warm-up frame (pipeline compilation on lavapipe), then N frames pipelined with
// engine::kFramesInFlight frames in flight exactly as `ramus render --repeat` does: frame k+1 is
// recorded and submitted before frame k is taken, and a frame's wall time is the interval between
// two frames' completions (the frame time of a continuous renderer); `--in-flight 1` takes each
// frame before submitting the next instead (frames that cannot overlap on the device). Medians over
// the N frames of the wall time, the frame's GPU time (RenderedFrame::gpu_ms: first pass start to
// last pass end), the CPU time of declaring/recording/submitting (RenderedFrame::cpu_ms) and each
// pass's GPU time (timestamps around every executed pass; a name that occurs twice in a frame is
// summed).
//
// MESH: `demo` (the built-in vessel tree, parameterized and framed as `ramus demo` renders it;
// the default when no mesh is given) or a file read_mesh takes, run through the `ramus param`
// pipeline (run_param: read, clean keeping every component, geometry::parameterize) so U exists;
// framed by the default orbit camera with --up (default y). Every mesh is read and parameterized
// before the Vulkan device is opened, so bad input fails first.
// --styles: `;`-separated entries, each a comma list of style names as --style takes.
//
// Output: a table on stdout; --csv: one row per (mesh, size, style) with the columns
//   mesh,triangles,size,width,height,style,frames,wall_ms_median,gpu_ms_median,cpu_ms_median,
//   passes_sum_ms,device,in_flight,gpu_ms:<pass>...
// (one gpu_ms:<pass> column per pass name, the union over the rows in execution order, empty
// where a row has no such pass; passes_sum_ms = the sum of the row's pass medians). A warning on
// stderr for each row whose passes_sum_ms differs from gpu_ms_median by more than 10% of it.
// --plot: an SVG stacked-bar chart, one group per (mesh, size), one bar per style stacking the
// pass medians (the JFA steps, whose names vary with the size, merged into one `jfa.steps`
// segment), with the wall median marked.
#include "tools/app/commands.h"
#include "tools/app/output_files.h"

#include "engine/core/error.h"
#include "engine/vulkan/context.h"
#include "geometry/error.h"
#include "geometry/mesh/mesh_scale.h"
#include "geometry/shapes/tube_tree.h"
#include "passes/frame/demo_scene.h"
#include "passes/frame/frame_renderer.h"
#include "passes/frame/scene_mesh.h"
#include "passes/frame/style_settings.h"
#include "tools/app/bench_mesh.h"
#include "tools/app/cli_options.h"
#include "tools/app/param_report.h"
#include "tools/app/svg_bars.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace ramus::app {
namespace {

using namespace ramus::frame;

struct Options {
    std::vector<std::string> meshes;
    std::string sizes = "1024x768,1920x1080";
    std::string styles = "isolines,contour;hatching";
    int frames = 10;
    int in_flight = int(engine::kFramesInFlight);
    std::string csv;
    std::string plot;
    std::string up = "y";
    std::string camera;
    bool validate = false;
};

struct StyleEntry {
    std::string name; ///< as given, trimmed
    StyleSettings settings;
};

struct Row {
    std::string mesh;
    std::string label;
    long long triangles = 0;
    ImageSize size;
    std::string style;
    int frames = 0;
    double wall = 0.0, gpu = 0.0, cpu = 0.0, passes_sum = 0.0;
    std::vector<std::pair<std::string, double>> passes; ///< median per pass, execution order
};

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) {
        return {};
    }
    return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::vector<std::string> split(const std::string& text, char sep) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (true) {
        const std::size_t end = text.find(sep, start);
        out.push_back(trim(text.substr(start, end - start)));
        if (end == std::string::npos) {
            return out;
        }
        start = end + 1;
    }
}

std::vector<ImageSize> parse_sizes(const std::string& text) {
    std::vector<ImageSize> out;
    for (const std::string& item : split(text, ',')) {
        try {
            out.push_back(parse_image_size(item));
        } catch (const std::invalid_argument& e) {
            throw std::invalid_argument(std::string("--sizes: ") + e.what());
        }
    }
    return out;
}

std::vector<StyleEntry> parse_styles(const std::string& text) {
    std::vector<StyleEntry> out;
    for (const std::string& entry : split(text, ';')) {
        if (entry.empty()) {
            throw std::invalid_argument("--styles: empty entry in '" + text +
                                        "' (entries are separated by ';')");
        }
        try {
            out.push_back({entry, make_style_settings({}, {{"style", entry}})});
        } catch (const std::invalid_argument& e) {
            std::string what = e.what();
            if (what.rfind("--style: ", 0) == 0) {
                what.erase(0, 9);
            }
            throw std::invalid_argument("--styles: '" + entry + "': " + what);
        }
    }
    return out;
}

double median(std::vector<double> v) {
    if (v.empty()) {
        return 0.0;
    }
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// A CSV field, quoted when it holds a separator, a quote or a line break (RFC 4180).
std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\r\n") == std::string::npos) {
        return s;
    }
    std::string out = "\"";
    for (char c : s) {
        out += c;
        if (c == '"') {
            out += '"';
        }
    }
    return out + "\"";
}

std::string fixed(double v, int digits = 3) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

/// Adds a row's pass names to the union, keeping execution order: a new name goes right after the
/// row's previous pass (or first).
void merge_names(std::vector<std::string>& names, const std::vector<std::string>& row) {
    std::size_t at = 0;
    for (const std::string& n : row) {
        const auto it = std::find(names.begin(), names.end(), n);
        if (it != names.end()) {
            at = std::size_t(it - names.begin()) + 1;
        } else {
            names.insert(names.begin() + std::ptrdiff_t(at), n);
            ++at;
        }
    }
}

/// The plot's segment of a pass: the JFA steps (jfa.stepI.kK, varying with the size) merged.
std::string plot_segment(const std::string& pass) {
    return pass.rfind("jfa.step", 0) == 0 ? std::string("jfa.steps") : pass;
}

/// One warm-up frame and `frames` timed frames, pipelined as `ramus render --repeat`.
std::vector<RenderedFrame> time_frames(FrameRenderer& renderer, const engine::GpuMesh& gpu,
                                       const std::vector<float>& scalar,
                                       const FrameOptions& options, const StyleSettings& style,
                                       int frames, std::size_t max_in_flight) {
    std::vector<RenderedFrame> out = render_pipelined(
        renderer, frames + 1,
        [&](int) { return renderer.submit_styled(gpu, scalar, options, style); }, max_in_flight);
    out.erase(out.begin()); // the warm-up frame
    return out;
}

Row summarize(const BenchMesh& m, ImageSize size, const StyleEntry& style,
              const std::vector<RenderedFrame>& frames) {
    Row row;
    row.mesh = m.name;
    row.label = m.label;
    row.triangles = static_cast<long long>(m.mesh.face_count());
    row.size = size;
    row.style = style.name;
    row.frames = int(frames.size());
    std::vector<double> wall, gpu, cpu;
    std::vector<std::string> order;
    std::map<std::string, std::vector<double>> per_pass;
    for (const RenderedFrame& f : frames) {
        wall.push_back(f.wall_ms);
        gpu.push_back(f.gpu_ms);
        cpu.push_back(f.cpu_ms);
        std::vector<std::string> names;
        std::map<std::string, double> sums;
        for (const engine::ScopeTiming& t : f.gpu_timings) {
            if (sums.find(t.name) == sums.end()) {
                names.push_back(t.name);
            }
            sums[t.name] += t.gpu_ms;
        }
        merge_names(order, names);
        for (const auto& [name, ms] : sums) {
            per_pass[name].push_back(ms);
        }
    }
    row.wall = median(wall);
    row.gpu = median(gpu);
    row.cpu = median(cpu);
    for (const std::string& name : order) {
        const double ms = median(per_pass[name]);
        row.passes.emplace_back(name, ms);
        row.passes_sum += ms;
    }
    return row;
}

/// The three largest passes, "name ms, ..." for the table.
std::string largest_passes(const Row& row) {
    std::vector<std::pair<std::string, double>> p = row.passes;
    std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
    std::string out;
    for (std::size_t i = 0; i < p.size() && i < 3; ++i) {
        out += (i ? ", " : "") + p[i].first + " " + fixed(p[i].second, 2);
    }
    return out;
}

void write_csv(const std::string& path, const std::vector<Row>& rows, const std::string& device,
               int in_flight) {
    std::vector<std::string> names;
    for (const Row& r : rows) {
        std::vector<std::string> n;
        for (const auto& p : r.passes) {
            n.push_back(p.first);
        }
        merge_names(names, n);
    }
    std::ofstream csv(path);
    csv << "mesh,triangles,size,width,height,style,frames,wall_ms_median,gpu_ms_median,"
           "cpu_ms_median,passes_sum_ms,device,in_flight";
    for (const std::string& n : names) {
        csv << ',' << csv_field("gpu_ms:" + n);
    }
    csv << '\n';
    for (const Row& r : rows) {
        csv << csv_field(r.mesh) << ',' << r.triangles << ',' << r.size.width << 'x'
            << r.size.height << ',' << r.size.width << ',' << r.size.height << ','
            << csv_field(r.style) << ',' << r.frames << ',' << fixed(r.wall) << ',' << fixed(r.gpu)
            << ',' << fixed(r.cpu) << ',' << fixed(r.passes_sum) << ',' << csv_field(device) << ','
            << in_flight;
        for (const std::string& n : names) {
            csv << ',';
            const auto it = std::find_if(r.passes.begin(), r.passes.end(),
                                         [&](const auto& p) { return p.first == n; });
            if (it != r.passes.end()) {
                csv << fixed(it->second);
            }
        }
        csv << '\n';
    }
    if (!csv) {
        throw std::runtime_error("cannot write " + path);
    }
}

void write_plot(const std::string& path, const std::vector<Row>& rows, const std::string& device,
                int frames) {
    SvgBarChart chart;
    chart.title = "Frame GPU time per pass (median of " + std::to_string(frames) + ") on " + device;
    chart.y_label = "ms";
    chart.marker_name = "wall median";
    for (const Row& r : rows) {
        std::vector<std::string> n;
        for (const auto& p : r.passes) {
            n.push_back(plot_segment(p.first));
        }
        n.erase(std::unique(n.begin(), n.end()), n.end());
        merge_names(chart.segment_names, n);
    }
    for (const Row& r : rows) {
        const std::string group = r.label + "\n" + std::to_string(r.size.width) + "x" +
                                  std::to_string(r.size.height) + ", " +
                                  std::to_string(r.triangles) + " triangles";
        if (chart.groups.empty() || chart.groups.back().label != group) {
            chart.groups.push_back({group, {}});
        }
        StackedBar bar;
        bar.label = r.style;
        bar.segments.assign(chart.segment_names.size(), 0.0);
        for (const auto& [name, ms] : r.passes) {
            const auto it = std::find(chart.segment_names.begin(), chart.segment_names.end(),
                                      plot_segment(name));
            bar.segments[std::size_t(it - chart.segment_names.begin())] += ms;
        }
        bar.marker = r.wall;
        chart.groups.back().bars.push_back(std::move(bar));
    }
    write_bar_svg(path, chart);
}

int run_bench(const Options& opt) {
    // Cheap checks first, then every mesh (read + parameterize), then the device.
    const std::vector<ImageSize> sizes = parse_sizes(opt.sizes);
    const std::vector<StyleEntry> styles = parse_styles(opt.styles);
    if (opt.frames < 1 || opt.frames > 1000) {
        throw std::invalid_argument("--frames must be within 1..1000");
    }
    if (opt.in_flight < 1 || opt.in_flight > int(engine::kFramesInFlight)) {
        throw std::invalid_argument("--in-flight must be 1 or " +
                                    std::to_string(engine::kFramesInFlight));
    }
    parse_up_axis(opt.up);
    if (!opt.camera.empty()) {
        parse_camera(opt.camera);
    }
    const std::vector<std::string> specs =
        opt.meshes.empty() ? std::vector<std::string>{"demo"} : opt.meshes;
    for (const std::string& spec : specs) {
        if (spec != "demo" && !std::filesystem::is_regular_file(spec)) {
            throw geometry::IoError("mesh '" + spec + "' not found (a mesh file or 'demo')");
        }
    }
    std::vector<BenchMesh> meshes;
    for (const std::string& spec : specs) {
        meshes.push_back(load_bench_mesh(spec, opt.up, opt.camera));
    }

    engine::Context context(engine::ContextConfig{}.validation(opt.validate));
    const std::string device = context.device_name();
    std::printf("device: %s\n", device.c_str());
    std::printf("%-28s %9s %-10s %-22s %9s %9s %8s %9s  %s\n", "mesh", "triangles", "size", "style",
                "wall_med", "gpu_med", "cpu_med", "pass_sum", "largest passes (ms)");
    std::fflush(stdout);
    std::vector<Row> rows;
    {
        FrameRenderer renderer(context);
        for (const BenchMesh& m : meshes) {
            const engine::GpuMesh gpu = upload_mesh(context, m.mesh);
            for (const ImageSize size : sizes) {
                FrameOptions options = m.options;
                options.width = size.width;
                options.height = size.height;
                for (const StyleEntry& style : styles) {
                    const std::vector<float> scalar =
                        m.scalar.empty()
                            ? resolve_vertex_scalar(m.mesh, style_scalar_spec(style.settings))
                            : m.scalar;
                    const Row row =
                        summarize(m, size, style,
                                  time_frames(renderer, gpu, scalar, options, style.settings,
                                              opt.frames, std::size_t(opt.in_flight)));
                    const std::string size_text =
                        std::to_string(size.width) + "x" + std::to_string(size.height);
                    std::printf("%-28s %9lld %-10s %-22s %9.2f %9.2f %8.2f %9.2f  %s\n",
                                m.label.c_str(), row.triangles, size_text.c_str(),
                                row.style.c_str(), row.wall, row.gpu, row.cpu, row.passes_sum,
                                largest_passes(row).c_str());
                    std::fflush(stdout);
                    if (std::abs(row.passes_sum - row.gpu) > 0.1 * row.gpu) {
                        std::fprintf(
                            stderr,
                            "ramus: warning: %s %s %s: the pass medians sum to %.3f ms, "
                            "%.1f%% off the GPU frame median %.3f ms\n",
                            m.label.c_str(), size_text.c_str(), row.style.c_str(), row.passes_sum,
                            row.gpu > 0.0 ? 100.0 * std::abs(row.passes_sum - row.gpu) / row.gpu
                                          : 100.0,
                            row.gpu);
                    }
                    rows.push_back(row);
                }
            }
            renderer.wait_idle(); // the GPU mesh goes out of scope
        }
    }
    if (opt.validate && context.validation_message_count() > 0) {
        throw engine::VulkanError(std::to_string(context.validation_message_count()) +
                                  " Vulkan validation messages");
    }
    OutputFiles outputs; // both files or neither
    if (!opt.csv.empty()) {
        write_csv(outputs.stage(opt.csv).string(), rows, device, opt.in_flight);
    }
    if (!opt.plot.empty()) {
        write_plot(outputs.stage(opt.plot).string(), rows, device, opt.frames);
    }
    outputs.commit();
    return 0;
}

} // namespace

void add_bench_frame_command(CLI::App& bench, CommandRun& run) {
    auto opt = std::make_shared<Options>();
    CLI::App* sub = bench.add_subcommand(
        "frame",
        "time the whole illustrative frame per mesh, size and style (wall, GPU, per pass)");
    sub->add_option("meshes", opt->meshes,
                    "mesh files (any format render takes; parameterized first) or 'demo' (the "
                    "built-in tree; the default)");
    sub->add_option("--sizes", opt->sizes, "comma-separated WxH list")->capture_default_str();
    sub->add_option("--styles", opt->styles,
                    "';'-separated entries, each a comma list of styles as --style takes")
        ->capture_default_str();
    sub->add_option("--frames", opt->frames, "timed frames per row (after one warm-up frame)")
        ->capture_default_str();
    sub->add_option("--in-flight", opt->in_flight,
                    "frames in flight: 2 (pipelined, as render --repeat) or 1 (each frame taken "
                    "before the next is submitted: GPU times without overlap)")
        ->capture_default_str();
    sub->add_option("--csv", opt->csv, "write the rows as CSV");
    sub->add_option("--plot", opt->plot, "write an SVG chart (per-pass GPU medians per style)");
    sub->add_option("--up", opt->up, "mesh files: world axis up on screen, y or z (demo: z)")
        ->capture_default_str();
    sub->add_option("--camera", opt->camera,
                    "orbit camera azimuth,elevation[,distance] (degrees; default framed)");
    sub->add_flag("--validate", opt->validate,
                  "enable the Khronos validation layer; any message is an error");
    sub->callback([&run, opt] {
        run = [opt] {
            return run_bench(*opt);
        };
    });
}

} // namespace ramus::app
