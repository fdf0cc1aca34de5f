// The coherent V (--v-mode coherent: passes/v_coherent_pass.h, frame/v_history.h) on lavapipe
// with validation (synchronization validation covers the history images shared by frames in
// flight): the per-frame V of a static camera scores 0 on the metric; while the camera moves the
// coherent V differs from the per-frame V and swims less; once it stops, or after a cut, the
// frame's V is exactly that view's per-frame V (no ghosting).
#include "passes/frame/coherence_metric.h"
#include "passes/frame/demo_scene.h"
#include "passes/frame/frame_renderer.h"
#include "passes/frame/scene_mesh.h"
#include "tests/engine/vk_test_fixture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

namespace {

using namespace ramus;

class VCoherentVk : public test::VulkanTest {
protected:
    void SetUp() override {
        test::VulkanTest::SetUp();
        if (IsSkipped()) {
            return;
        }
        if (!scene_) {
            scene_ = std::make_unique<frame::DemoScene>(
                frame::make_demo_scene(geometry::make_demo_vessel_tree()));
        }
        gpu_ = std::make_unique<engine::GpuMesh>(frame::upload_mesh(context(), scene_->mesh));
        renderer_ = std::make_unique<frame::FrameRenderer>(context());
        base_ = frame::demo_frame_options(256, 192);
        base_.vessel_radius = scene_->scale.radius;
        base_.surface_sample = true;
    }
    void release_resources() override {
        renderer_.reset();
        gpu_.reset();
    }
    frame::StyleSettings style(const char* mode) const {
        return frame::make_style_settings({}, {{"style", "hatching"}, {"v-mode", mode}});
    }
    /// Renders one frame at `azimuth_offset` degrees from the demo camera.
    frame::SurfaceSample render(const frame::StyleSettings& st, float azimuth_offset) {
        frame::FrameOptions o = base_;
        o.camera.azimuth_deg += azimuth_offset;
        return *renderer_->render_styled(*gpu_, scene_->scalar, o, st).surface;
    }
    static std::unique_ptr<frame::DemoScene> scene_;
    std::unique_ptr<engine::GpuMesh> gpu_;
    std::unique_ptr<frame::FrameRenderer> renderer_;
    frame::FrameOptions base_;
};
std::unique_ptr<frame::DemoScene> VCoherentVk::scene_;

// Largest |a − b| over pixels where both are finite; -1 when the infinities differ.
double max_difference(const frame::SurfaceSample& a, const frame::SurfaceSample& b) {
    double worst = 0.0;
    for (std::size_t i = 0; i < a.v.size(); ++i) {
        if (std::isinf(a.v[i]) != std::isinf(b.v[i])) {
            return -1.0;
        }
        if (std::isfinite(a.v[i])) {
            worst = std::max(worst, double(std::abs(a.v[i] - b.v[i])));
        }
    }
    return worst;
}

TEST_F(VCoherentVk, StaticCameraScoresZero) {
    const auto st = style("frame");
    const frame::SurfaceSample a = render(st, 0.0f), b = render(st, 0.0f);
    frame::CoherenceMeter meter({scene_->scale.radius});
    meter.add(a, b);
    // Identical frames; only the reprojection's rounding (bilinear weights a hair off 0/1).
    EXPECT_GT(meter.stats().pixels, 1000);
    EXPECT_LT(meter.stats().mean, 1e-4);
    EXPECT_LT(meter.stats().p95, 1e-3);
    EXPECT_EQ(meter.stats().jump_share, 0.0);
}

TEST_F(VCoherentVk, EqualsThePerFrameVOnceTheCameraStops) {
    const auto coherent = style("coherent");
    frame::SurfaceSample moving;
    for (int i = 0; i < 8; ++i) {
        moving = render(coherent, 0.5f * float(i));
    }
    const frame::SurfaceSample per_frame_moving = render(style("frame"), 3.5f);
    // While moving, V is carried (otherwise this test would not test anything).
    EXPECT_GT(max_difference(moving, per_frame_moving), 1e-3 * scene_->scale.radius);
    // Back to coherent (a fresh history: the mode switch dropped it), moving, then stopped.
    for (int i = 0; i < 8; ++i) {
        render(coherent, 0.5f * float(i));
    }
    const frame::SurfaceSample stopped = render(coherent, 3.5f);
    EXPECT_EQ(max_difference(stopped, per_frame_moving), 0.0);
}

TEST_F(VCoherentVk, ACutDropsTheHistory) {
    const auto coherent = style("coherent");
    for (int i = 0; i < 6; ++i) {
        render(coherent, 0.5f * float(i));
    }
    const frame::SurfaceSample after_cut = render(coherent, 45.0f);
    const frame::SurfaceSample per_frame = render(style("frame"), 45.0f);
    EXPECT_EQ(max_difference(after_cut, per_frame), 0.0);
}

TEST_F(VCoherentVk, SwimsLessThanThePerFrameV) {
    double mean[2], jumps[2];
    const char* modes[2] = {"frame", "coherent"};
    for (int m = 0; m < 2; ++m) {
        const auto st = style(modes[m]);
        frame::CoherenceMeter meter({scene_->scale.radius});
        frame::SurfaceSample previous = render(st, 0.0f);
        for (int i = 1; i < 16; ++i) {
            frame::SurfaceSample next = render(st, 0.5f * float(i));
            meter.add(previous, next);
            previous = std::move(next);
        }
        mean[m] = meter.stats().mean;
        jumps[m] = meter.stats().jump_share;
        std::printf("[coherence] %s: mean |dV| %.4f r, jumps %.4f%%\n", modes[m], mean[m],
                    100.0 * jumps[m]);
    }
    EXPECT_GT(mean[0], 0.0);
    EXPECT_LT(mean[1], 0.8 * mean[0]);
    EXPECT_LE(jumps[1], jumps[0]);
}

} // namespace
