// Golden image of the built-in demo tree (`ramus demo` settings) on lavapipe, with validation.
// Reference: tests/golden/demo_tree_320x240.png (regenerate only with tools/update-goldens.sh).
// Tolerance (tests/golden/README.md): PSNR >= 40 dB over RGB, and at most 0.1% of pixels with a
// channel differing by more than 5/255 (Filament's renderdiff criteria). A failure writes the
// render and an amplified diff image under <build>/golden-failures/. Two renders in one process
// must be bit-identical (no time-dependent input).
#include "tests/engine/vk_test_fixture.h"
#include "tests/support/shared_data.h"

#include "engine/core/png_io.h"
#include "geometry/shapes/tube_tree.h"
#include "passes/frame/demo_scene.h"
#include "passes/frame/frame_renderer.h"
#include "passes/frame/scene_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

namespace {

constexpr std::uint32_t kWidth = 320;
constexpr std::uint32_t kHeight = 240;
constexpr double kMinPsnrDb = 40.0;
constexpr int kMaxChannelDiff = 5;
constexpr double kMaxFailingFraction = 0.001;

std::filesystem::path golden_path() {
    return ramus::test::source_dir() / "tests" / "golden" / "demo_tree_320x240.png";
}

class RenderGolden : public ramus::test::VulkanTest {};

} // namespace

TEST_F(RenderGolden, DemoTreeMatchesReferenceAndIsDeterministic) {
    using namespace ramus;
    const geometry::TubeTree tree = geometry::make_demo_vessel_tree();
    frame::RenderedFrame first, second;
    {
        const engine::GpuMesh mesh = frame::upload_mesh(context(), tree.mesh);
        frame::FrameRenderer renderer(context());
        const frame::FrameOptions options = frame::demo_frame_options(kWidth, kHeight);
        first = renderer.render(mesh, options);
        second = renderer.render(mesh, options);
    }
    ASSERT_EQ(first.rgba.size(), std::size_t{kWidth} * kHeight * 4);
    EXPECT_TRUE(first.rgba == second.rgba) << "two renders of the same frame differ";

    ASSERT_TRUE(std::filesystem::exists(golden_path()))
        << "missing " << golden_path() << " (tools/update-goldens.sh creates it)";
    const engine::Rgba8Image golden = engine::read_png_rgba(golden_path());
    ASSERT_EQ(golden.width, kWidth);
    ASSERT_EQ(golden.height, kHeight);

    double squared = 0.0;
    std::size_t failing = 0;
    std::vector<std::uint8_t> diff(first.rgba.size());
    for (std::size_t p = 0; p < std::size_t{kWidth} * kHeight; ++p) {
        int worst = 0;
        for (int c = 0; c < 3; ++c) {
            const int d = int(first.rgba[4 * p + c]) - int(golden.pixels[4 * p + c]);
            squared += double(d) * d;
            worst = std::max(worst, std::abs(d));
        }
        failing += worst > kMaxChannelDiff;
        const auto shown = static_cast<std::uint8_t>(std::min(255, worst * 16));
        diff[4 * p + 0] = shown;
        diff[4 * p + 1] = shown;
        diff[4 * p + 2] = shown;
        diff[4 * p + 3] = 255;
    }
    const double mse = squared / (3.0 * kWidth * kHeight);
    const double psnr = mse == 0.0 ? INFINITY : 10.0 * std::log10(255.0 * 255.0 / mse);
    const double fraction = double(failing) / (double(kWidth) * kHeight);
    RecordProperty("psnr_db", std::to_string(psnr));
    RecordProperty("failing_fraction", std::to_string(fraction));
    const bool ok = psnr >= kMinPsnrDb && fraction <= kMaxFailingFraction;
    if (!ok) {
        const auto dir = ramus::test::binary_dir() / "golden-failures";
        std::filesystem::create_directories(dir);
        frame::write_frame_png(dir / "demo_tree_320x240.png", first);
        engine::write_png(dir / "demo_tree_320x240_diff.png", kWidth, kHeight, 4, diff);
    }
    EXPECT_GE(psnr, kMinPsnrDb);
    EXPECT_LE(fraction, kMaxFailingFraction)
        << failing << " pixels differ by more than " << kMaxChannelDiff << "/255";
}
