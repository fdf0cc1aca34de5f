// `ramus demo [--out DIR] [--size WxH] [--verbose] [--validate] [--no-gallery]`: the built-in
// default — the generated demo vessel tree (geometry/shapes/tube_tree.h), rendered shaded into
// DIR/demo.png; then the tree is parameterized (geometry::parameterize) and the gallery: one PNG
// per style plus the combinations of the paper's Figures 10 and 17 (DIR/<name>.png, scalar = the
// local tube radius), each path printed.
#include "tools/app/commands.h"
#include "tools/app/output_files.h"

#include "engine/core/error.h"
#include "engine/vulkan/context.h"
#include "geometry/shapes/tube_tree.h"
#include "passes/frame/demo_scene.h"
#include "passes/frame/frame_renderer.h"
#include "passes/frame/scene_mesh.h"
#include "passes/frame/style_presets.h"
#include "tools/app/cli_options.h"
#include "tools/app/repeat_timings.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace ramus::app {
namespace {

using namespace ramus::frame;

struct DemoArgs {
    std::string out = "out";
    std::string size = "1280x720";
    int repeat = 1;
    bool verbose = false;
    bool validate = false;
    bool no_gallery = false;
};

int run_demo(const DemoArgs& args) {
    const ImageSize size = parse_image_size(args.size);
    const FrameOptions options = demo_frame_options(size.width, size.height);
    const geometry::TubeTree tree = geometry::make_demo_vessel_tree();
    engine::Context context(
        engine::ContextConfig{}.validation(args.validate).print_devices(args.verbose));
    const std::filesystem::path path = std::filesystem::path(args.out) / "demo.png";
    // All images or none: each is staged in DIR and renamed once every one was rendered.
    std::filesystem::create_directories(args.out);
    OutputFiles outputs;
    {
        const engine::GpuMesh mesh = upload_mesh(context, tree.mesh);
        FrameRenderer renderer(context);
        if (args.repeat < 1 || args.repeat > 1000) {
            throw std::invalid_argument("--repeat must be within 1..1000");
        }
        RenderedFrame frame;
        std::vector<RenderedFrame> repeats;
        // With --repeat, one extra warm-up frame (pipeline compilation on lavapipe) is left out.
        const int renders = args.repeat > 1 ? args.repeat + 1 : 1;
        for (int i = 0; i < renders; ++i) {
            repeats.push_back(renderer.render(mesh, options));
        }
        if (args.repeat > 1) {
            repeats.erase(repeats.begin());
            print_repeat_timings(repeats);
        }
        frame = std::move(repeats.back());
        write_frame_png(outputs.stage(path), frame);
        if (args.verbose) {
            for (const engine::ScopeTiming& t : frame.gpu_timings) {
                std::fprintf(stderr, "ramus: gpu %-12s %8.2f ms\n", t.name.c_str(), t.gpu_ms);
            }
            std::fprintf(stderr, "ramus: frame %ux%u in %.2f ms (wall)\n", frame.width,
                         frame.height, frame.wall_ms);
        }
    }
    if (args.validate && context.validation_message_count() > 0) {
        throw engine::VulkanError(std::to_string(context.validation_message_count()) +
                                  " Vulkan validation messages");
    }
    if (args.no_gallery) {
        outputs.commit();
        std::printf("%s\n", path.string().c_str());
        return 0;
    }
    std::vector<std::filesystem::path> written{path};
    // Gallery: U from the detected root (paper Section 3), the scalar = local tube radius.
    const DemoScene scene = make_demo_scene(tree);
    FrameOptions gallery_options = options;
    gallery_options.vessel_radius = scene.scale.radius;
    {
        const engine::GpuMesh gpu = upload_mesh(context, scene.mesh, "u");
        FrameRenderer renderer(context);
        for (const StylePreset& preset : demo_gallery()) {
            const StyleSettings style = preset_style_options(preset, size.height);
            std::vector<RenderedFrame> frames;
            const int renders = args.repeat > 1 ? args.repeat + 1 : 1;
            for (int i = 0; i < renders; ++i) {
                frames.push_back(renderer.render_styled(gpu, scene.scalar, gallery_options, style));
            }
            if (args.repeat > 1) {
                frames.erase(frames.begin());
                std::vector<double> wall;
                for (const RenderedFrame& f : frames) {
                    wall.push_back(f.wall_ms);
                }
                std::sort(wall.begin(), wall.end());
                std::fprintf(stderr, "ramus: %-30s %ux%u median %8.1f ms  min %8.1f ms (n=%zu)\n",
                             preset.name.c_str(), size.width, size.height, wall[wall.size() / 2],
                             wall.front(), wall.size());
            }
            const RenderedFrame& frame = frames.back();
            const std::filesystem::path p =
                std::filesystem::path(args.out) / (preset.name + ".png");
            write_frame_png(outputs.stage(p), frame);
            if (args.verbose) {
                std::fprintf(stderr, "ramus: %s in %.1f ms (wall)\n", preset.name.c_str(),
                             frame.wall_ms);
            }
            written.push_back(p);
        }
    }
    if (args.validate && context.validation_message_count() > 0) {
        throw engine::VulkanError(std::to_string(context.validation_message_count()) +
                                  " Vulkan validation messages");
    }
    outputs.commit();
    for (const std::filesystem::path& p : written) {
        std::printf("%s\n", p.string().c_str());
    }
    return 0;
}

} // namespace

void add_demo_command(CLI::App& root, CommandRun& run) {
    auto args = std::make_shared<DemoArgs>();
    CLI::App* sub =
        root.add_subcommand("demo", "render the built-in demo vessel tree into DIR/demo.png");
    sub->add_option("--out", args->out, "output directory (default out/)");
    sub->add_option("--size", args->size, "image size WIDTHxHEIGHT (default 1280x720)");
    sub->add_option(
        "--repeat", args->repeat,
        "render demo.png and each gallery style N times and print the median times (timing; "
        "default 1)");
    sub->add_flag("--verbose", args->verbose, "print the device, per-pass GPU times");
    sub->add_flag("--no-gallery", args->no_gallery, "only DIR/demo.png (no style gallery)");
    sub->add_flag("--validate", args->validate,
                  "enable the Khronos validation layer; any message is an error");
    sub->callback([&run, args] {
        run = [args] {
            return run_demo(*args);
        };
    });
}

} // namespace ramus::app
