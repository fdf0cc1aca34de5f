// A program that embeds Ramus the way another application would: it links only ramus::geometry
// and ramus::frame (no tools/, no CLI11), parameterizes a generated vessel tree and renders an
// illustrative frame into memory (two frames in flight), with the Khronos validation layer on.
// Exit 0 when the frame shows the tree (over 5% of the pixels) with visible default hatching (over
// a fifth of the tree's pixels at least 30% darker than the plain shaded frame) and no validation
// message arrived; 77 (ctest's skip code) without a Vulkan device. RAMUS_CONSUMER_PNG=FILE saves
// the hatched frame.
#include "engine/core/error.h"
#include "engine/vulkan/context.h"
#include "geometry/mesh/mesh_scale.h"
#include "geometry/param/parameterize.h"
#include "geometry/shapes/tube_tree.h"
#include "passes/frame/frame_renderer.h"
#include "passes/frame/scene_mesh.h"
#include "passes/frame/style_settings.h"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>

int main() {
    using namespace ramus;
    if (!engine::vulkan_device_available()) {
        std::printf("consumer: no Vulkan device, skipped\n");
        return 77;
    }
    try {
        geometry::TubeTree tree = geometry::make_tube_tree(geometry::TubeShape::y);
        const geometry::Parameterization p = geometry::parameterize(tree.mesh);
        if (p.roots.size() != 1 || p.critical.minima < 1) {
            std::fprintf(stderr, "consumer: unexpected parameterization\n");
            return 1;
        }
        tree.mesh.vertex_fields["u"] = p.U;
        auto log = std::make_shared<engine::ValidationLog>();
        engine::Context context(engine::ContextConfig{}.validation(true).validation_log(log));
        std::size_t surface = 0, strokes = 0;
        {
            const engine::GpuMesh mesh = frame::upload_mesh(context, tree.mesh);
            std::vector<float> scalar(mesh.vertex_count(), 0.0f);
            frame::FrameRenderer renderer(context);
            frame::FrameOptions options;
            options.width = 320;
            options.height = 240;
            options.camera.up = engine::UpAxis::Z;
            options.vessel_radius = geometry::measure_mesh(tree.mesh.V, tree.mesh.F).radius;
            const frame::StyleSettings style =
                frame::make_style_settings({}, {{"style", "hatching"}});
            const frame::StyleSettings shaded =
                frame::make_style_settings({}, {{"style", "shaded"}});
            // Two frames in flight, then both taken.
            const std::uint64_t a = renderer.submit_styled(mesh, scalar, options, style);
            options.camera.azimuth_deg += 10.0f;
            const std::uint64_t b = renderer.submit_styled(mesh, scalar, options, style);
            renderer.take(a);
            const frame::RenderedFrame f = renderer.take(b);
            const frame::RenderedFrame plain =
                renderer.render_styled(mesh, scalar, options, shaded);
            if (const char* out = std::getenv("RAMUS_CONSUMER_PNG")) {
                frame::write_frame_png(out, f);
            }
            for (std::size_t i = 0; i + 3 < f.rgba.size(); i += 4) {
                const int lit = plain.rgba[i] + plain.rgba[i + 1] + plain.rgba[i + 2];
                const int hatched = f.rgba[i] + f.rgba[i + 1] + f.rgba[i + 2];
                if (lit != 3 * 255) {
                    ++surface;
                    strokes += 10 * hatched <= 7 * lit ? 1 : 0;
                }
            }
        }
        if (log->count.load() != 0) {
            std::fprintf(stderr, "consumer: %llu validation messages, first: %s\n",
                         static_cast<unsigned long long>(log->count.load()),
                         log->first_messages().empty() ? "" : log->first_messages()[0].c_str());
            return 1;
        }
        const std::size_t pixels = 320 * 240;
        std::printf("consumer: %zu surface pixels, %zu stroke pixels of %zu\n", surface, strokes,
                    pixels);
        return surface > pixels / 20 && strokes > surface / 5 ? 0 : 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "consumer: error: %s\n", e.what());
        return 1;
    }
}
