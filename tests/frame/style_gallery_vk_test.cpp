// Golden images of every `ramus demo` gallery style (style_options.h demo_gallery) on the built-in
// tree (make_demo_scene: U from the detected root, scalar = the local tube radius), rendered by
// FrameRenderer::render_styled exactly as `ramus demo` does (auto keys filled from the frame,
// world lengths from r̄) on lavapipe with validation.
// Tolerance (tests/golden/README.md): PSNR >= 40 dB over RGB and at most 0.1% of the pixels with
// a channel off by more than 5/255. Goldens: tests/golden/composite_<name>_320x240.png; write them
// with RAMUS_UPDATE_GOLDENS=1 (tools/update-goldens.sh; then inspect and commit).
#include "tests/engine/vk_test_fixture.h"

#include "engine/core/png_io.h"
#include "geometry/shapes/tube_tree.h"
#include "passes/frame/demo_scene.h"
#include "passes/frame/frame_renderer.h"
#include "passes/frame/scene_mesh.h"
#include "passes/frame/style_presets.h"
#include "passes/frame/style_settings.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <gtest/gtest.h>

namespace {

class StyleGallery : public ramus::test::VulkanTest {};

struct Diff {
    double psnr = 0.0;
    double fraction = 0.0;
};

Diff compare(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
    double se = 0.0;
    std::size_t failing = 0;
    for (std::size_t i = 0; i < a.size(); i += 4) {
        bool bad = false;
        for (int c = 0; c < 3; ++c) {
            const int d = int(a[i + c]) - int(b[i + c]);
            se += double(d) * d;
            bad = bad || std::abs(d) > 5;
        }
        failing += bad;
    }
    const double n = double(a.size() / 4);
    const double mse = se / (3.0 * n);
    return {mse == 0.0 ? 999.0 : 10.0 * std::log10(255.0 * 255.0 / mse), double(failing) / n};
}

} // namespace

TEST_F(StyleGallery, GoldenImagePerStyle) {
    using namespace ramus;
    const std::uint32_t w = 320, h = 240;
    const frame::DemoScene scene = frame::make_demo_scene(geometry::make_demo_vessel_tree());
    frame::FrameOptions options = frame::demo_frame_options(w, h);
    options.vessel_radius = scene.scale.radius;
    const bool update = std::getenv("RAMUS_UPDATE_GOLDENS") != nullptr;
    const std::filesystem::path dir = std::filesystem::path(RAMUS_SOURCE_DIR) / "tests/golden";
    const engine::GpuMesh gpu = frame::upload_mesh(context(), scene.mesh, "u");
    frame::FrameRenderer renderer(context());
    for (const frame::StylePreset& preset : frame::demo_gallery()) {
        SCOPED_TRACE(preset.name);
        const frame::StyleSettings style = frame::preset_style_options(preset, h);
        const auto a = renderer.render_styled(gpu, scene.scalar, options, style);
        const auto b = renderer.render_styled(gpu, scene.scalar, options, style);
        // The contour quads are appended by atomics in any order and overlapping quads' depth
        // then depends on the draw order, so two renders may differ in a few contour pixels.
        std::size_t differing = 0;
        for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
            differing += std::memcmp(&a.rgba[i], &b.rgba[i], 4) != 0;
        }
        EXPECT_LE(differing, std::size_t(w) * h / 1000) << "not reproducible";
        const auto path = dir / ("composite_" + preset.name + "_320x240.png");
        if (update) {
            engine::write_png(path, w, h, 4, a.rgba);
            continue;
        }
        if (!std::filesystem::exists(path)) {
            ADD_FAILURE() << "missing golden " << path << " (RAMUS_UPDATE_GOLDENS=1 writes it)";
            continue;
        }
        const auto golden = engine::read_png_rgba(path);
        ASSERT_EQ(golden.width, w);
        ASSERT_EQ(golden.height, h);
        const Diff d = compare(golden.pixels, a.rgba);
        std::printf("[ golden %s ] PSNR %.1f dB, %.4f%% pixels off by > 5/255 (%zu differ "
                    "between two renders)\n",
                    preset.name.c_str(), d.psnr, 100.0 * d.fraction, differing);
        EXPECT_GE(d.psnr, 40.0);
        EXPECT_LE(d.fraction, 0.001);
    }
}

// The old behaviour this guards against: world-unit defaults fixed for the demo tree, so a mesh in
// other units rendered saturated V, no strokes or a glow of the wrong size; and float overflow or
// absolute floors (|eye - p|^2, near * far, a 1e-3 depth floor), so meshes in micrometres or in
// units of 1e20 did not render. The tree scaled uniformly (r̄ measured from the GPU mesh:
// options.vessel_radius = 0) must render every style like the original within the golden
// tolerance, from 1e-6 to 1e20.
TEST_F(StyleGallery, ScaledMeshRendersTheSameImages) {
    using namespace ramus;
    const std::uint32_t w = 320, h = 240;
    const frame::DemoScene scene = frame::make_demo_scene(geometry::make_demo_vessel_tree());
    const frame::FrameOptions options = frame::demo_frame_options(w, h);
    const engine::GpuMesh small_gpu = frame::upload_mesh(context(), scene.mesh, "u");
    frame::FrameRenderer renderer(context());
    const std::vector<frame::StylePreset> gallery = frame::demo_gallery();
    std::vector<std::vector<std::uint8_t>> reference;
    for (const frame::StylePreset& preset : gallery) {
        reference.push_back(renderer
                                .render_styled(small_gpu, scene.scalar, options,
                                               frame::preset_style_options(preset, h))
                                .rgba);
    }
    for (const double scale : {1e-6, 1e-3, 1e3, 1e20}) {
        geometry::Mesh scaled = scene.mesh;
        scaled.V *= scale;
        scaled.vertex_fields["u"] *= scale;
        const engine::GpuMesh gpu = frame::upload_mesh(context(), scaled, "u");
        EXPECT_NEAR(renderer.measure(gpu).radius / renderer.measure(small_gpu).radius / scale, 1.0,
                    1e-4);
        for (std::size_t i = 0; i < gallery.size(); ++i) {
            SCOPED_TRACE(gallery[i].name + " at scale " + std::to_string(scale));
            const frame::StyleSettings style = frame::preset_style_options(gallery[i], h);
            const auto b = renderer.render_styled(gpu, scene.scalar, options, style);
            const Diff d = compare(reference[i], b.rgba);
            std::printf("[ scaled x%g %s ] PSNR %.1f dB, %.4f%% pixels off by > 5/255\n", scale,
                        gallery[i].name.c_str(), d.psnr, 100.0 * d.fraction);
            EXPECT_GE(d.psnr, 40.0);
            EXPECT_LE(d.fraction, 0.001);
        }
    }
}
