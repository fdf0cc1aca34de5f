// `ramus demo [--out DIR] [--size WxH] [--verbose] [--validate] [--no-gallery]`: the built-in
// default — the generated demo vessel tree (geometry/shapes/tube_tree.h), rendered shaded into
// DIR/demo.png; then root detection (geometry::detect_root) and U (geometry::compute_u) and the
// gallery: one PNG per style plus the combinations of the paper's Figures 10 and 17
// (DIR/<name>.png, scalar = the local tube radius), each path printed.
#include "tools/app/commands.h"

#include "engine/core/error.h"
#include "engine/vulkan/context.h"
#include "geometry/error.h"
#include "geometry/features/root_detection.h"
#include "geometry/param/u_coordinate.h"
#include "geometry/shapes/tube_tree.h"
#include "tools/app/cli_options.h"
#include "tools/app/frame_renderer.h"
#include "tools/app/style_options.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace ramus::app {
namespace {

struct DemoArgs {
    std::string out = "out";
    std::string size = "1280x720";
    int repeat = 1;
    bool verbose = false;
    bool validate = false;
    bool no_gallery = false;
};

struct GalleryItem {
    const char* name;
    const char* style; ///< style-option assignments "key=value;..."
};

// docs/gallery/README.md lists the paper figure of each.
constexpr GalleryItem kGallery[] = {
    {"uv", "style=uv"},
    {"u", "style=u"},
    {"v", "style=v"},
    {"isolines", "style=isolines"},
    {"hatching", "style=hatching"},
    {"glow", "style=glow,isolines;glow-line-spacing=6"},
    {"contour", "style=contour"},
    {"contour_dashed", "style=contour;contour-dashed=true;contour-chroma=false;"
                       "contour-dash-scalar=true"},
    {"contour_arrows", "style=contour;contour-arrows=true;contour-width=14;contour-chroma=false;"
                       "contour-colour=0.1,0.1,0.45"},
    {"decals", "style=decals"},
    {"texture", "style=texture"},
    {"stipple", "style=stipple"},
    {"scalar", "style=scalar"},
    {"hatching_scalar", "style=hatching;hatching-scalar-variation=true"},
    {"fig10_glow_hatching", "style=glow,hatching;base-colour=0.85,0.85,0.85;"
                            "glow-colour=0.9,0.55,0.1"},
    {"fig17_scalar_chroma_hatching", "style=scalar,contour,hatching;hatching-ink=0.6"},
};

StyleOptions gallery_style(const GalleryItem& item, std::uint32_t height) {
    StyleOptions o;
    std::string spec = item.style;
    std::size_t start = 0;
    while (start < spec.size()) {
        const std::size_t end = std::min(spec.find(';', start), spec.size());
        const std::string kv = spec.substr(start, end - start);
        const std::size_t eq = kv.find('=');
        set_style_parameter(o, kv.substr(0, eq), kv.substr(eq + 1));
        start = end + 1;
    }
    // Pixel sizes are tuned for 480 rows; keep the look at other sizes.
    const float k = std::max(1.0f, float(height) / 480.0f);
    o.params.glow_radius *= float(height) / 240.0f;
    o.params.contour.width *= k;
    o.params.line_width *= k;
    return o;
}

int run_demo(const DemoArgs& args) {
    const ImageSize size = parse_image_size(args.size);
    const FrameOptions options = demo_frame_options(size.width, size.height);
    const geometry::TubeTree tree = geometry::make_demo_vessel_tree();
    engine::Context context(
        engine::ContextConfig{}.validation(args.validate).print_devices(args.verbose));
    const std::filesystem::path path = std::filesystem::path(args.out) / "demo.png";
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
        write_frame_png(path, frame);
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
    std::printf("%s\n", path.string().c_str());
    if (args.no_gallery) {
        return 0;
    }
    // Gallery: U from the detected root (paper Section 3), the scalar = local tube radius.
    geometry::Mesh mesh = tree.mesh;
    int root = -1;
    try {
        const geometry::RootDetection rd = geometry::detect_root(mesh);
        if (rd.root >= 0) {
            root = rd.endpoints[static_cast<std::size_t>(rd.root)].vertex;
        }
    } catch (const geometry::Error&) {
        root = -1; // fall back to the generator's root end below
    }
    if (root < 0) {
        Eigen::Index nearest = 0;
        (mesh.V.rowwise() - tree.root.position.transpose())
            .rowwise()
            .squaredNorm()
            .minCoeff(&nearest);
        root = static_cast<int>(nearest);
    }
    mesh.vertex_fields["u"] = geometry::compute_u(mesh, root).U;
    std::vector<float> scalar(static_cast<std::size_t>(tree.local_radius.size()));
    for (std::size_t i = 0; i < scalar.size(); ++i) {
        scalar[i] = static_cast<float>(tree.local_radius(static_cast<Eigen::Index>(i)));
    }
    {
        const engine::GpuMesh gpu = upload_mesh(context, mesh, "u");
        FrameRenderer renderer(context);
        for (const GalleryItem& item : kGallery) {
            const StyleOptions style = gallery_style(item, size.height);
            const RenderedFrame frame = renderer.render_styled(gpu, scalar, options, style);
            const std::filesystem::path p =
                std::filesystem::path(args.out) / (std::string(item.name) + ".png");
            write_frame_png(p, frame);
            if (args.verbose) {
                std::fprintf(stderr, "ramus: %s in %.1f ms (wall)\n", item.name, frame.wall_ms);
            }
            std::printf("%s\n", p.string().c_str());
        }
    }
    if (args.validate && context.validation_message_count() > 0) {
        throw engine::VulkanError(std::to_string(context.validation_message_count()) +
                                  " Vulkan validation messages");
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
    sub->add_option("--repeat", args->repeat,
                    "render N times and print median GPU/wall times (timing; default 1)");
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
