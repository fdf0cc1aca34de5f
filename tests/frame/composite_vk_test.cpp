// Illustrative compositing end to end on lavapipe with validation (mask/depth -> contour ->
// depth-aware JFA -> V -> composite): properties read back from the composite image.
//   hatching (paper Eq. 5-9): stroke count along a straight tube = bin centres in the visible U
//     range, so it grows linearly with f; Eq. 8/9 removes strokes beyond length l from the contour
//   glow (paper 4.2): radius in pixels = R (d_ref / d)^3, larger for the nearer of two tubes
//   chroma-depth (paper 4.4): the margin's hue orders by depth (red near, blue far)
//   contour margin: the requested screen width (pixels) and world width, +-1 px; both margins of
//     the farther of two crossing tubes
#include "engine/core/error.h"
#include "passes/frame/screen_region.h"
#include "tests/frame/composite_runner.h"

#include <algorithm>
#include <cstdio>
#include <gtest/gtest.h>

namespace {

using ramus::passes::CompositeParams;
using ramus::test::CompositeResult;
using ramus::test::CompositeRunner;
using ramus::test::CompositeScene;
using ramus::test::CompositeView;

float luminance(const CompositeResult& r, std::size_t i) {
    return (0.2126f * r.rgba[4 * i] + 0.7152f * r.rgba[4 * i + 1] + 0.0722f * r.rgba[4 * i + 2]) /
           255.0f;
}

/// Hue in degrees [0, 360) of an RGBA8 pixel.
float hue(const CompositeResult& r, std::size_t i) {
    const float R = r.rgba[4 * i], G = r.rgba[4 * i + 1], B = r.rgba[4 * i + 2];
    const float mx = std::max({R, G, B}), mn = std::min({R, G, B});
    if (mx - mn < 1e-3f) {
        return 0.0f;
    }
    float h;
    if (mx == R) {
        h = 60.0f * std::fmod((G - B) / (mx - mn), 6.0f);
    } else if (mx == G) {
        h = 60.0f * ((B - R) / (mx - mn) + 2.0f);
    } else {
        h = 60.0f * ((R - G) / (mx - mn) + 4.0f);
    }
    return h < 0.0f ? h + 360.0f : h;
}

/// Plain white surface, no shading, ink black: only the tested style changes pixels.
CompositeParams plain(std::uint32_t styles) {
    CompositeParams p;
    p.styles = styles;
    p.shading = false;
    p.base_colour = {1.0f, 1.0f, 1.0f};
    p.background = {1.0f, 1.0f, 1.0f, 1.0f};
    p.ink = {0.0f, 0.0f, 0.0f};
    return p;
}

/// Horizontal tube of radius 1 along x at distance 10, U = x + 20.
CompositeScene horizontal_tube() {
    CompositeScene s;
    s.add_cylinder({-20.0f, 0.0f, 0.0f}, {20.0f, 0.0f, 0.0f}, 1.0f, 96, 16);
    return s;
}

/// Dark runs (luminance < 0.5) along row y between columns x0 and x1.
int dark_runs(const CompositeResult& r, int y, int x0, int x1) {
    int runs = 0;
    bool dark = false;
    for (int x = x0; x < x1; ++x) {
        const bool d = luminance(r, r.at(x, y)) < 0.5f;
        runs += d && !dark;
        dark = d;
    }
    return runs;
}

} // namespace

TEST(CompositeVk, HatchingStrokeCountGrowsLinearlyWithFrequency) {
    CompositeRunner runner;
    const CompositeScene scene = horizontal_tube();
    CompositeView view;
    const int y = view.height / 2 - 90; // ~10 px inside the upper silhouette: V small
    const int x0 = 4, x1 = view.width - 4;
    std::vector<double> fs, counts;
    for (float f : {2.0f, 4.0f, 8.0f, 12.0f}) {
        CompositeParams p = plain(ramus::passes::kStyleHatching);
        p.hatching.frequency = f;
        p.hatching.layers = 1;
        p.hatching.tilt = 0.0f;
        p.hatching.length_variation = 0.0f;
        p.hatching.width_variation = 0.0f;
        p.hatching.width = 0.1f;
        p.hatching.length = 100.0f; // no length limit here
        p.hatching.ink = 1.0f;
        const CompositeResult r = runner.run(scene, p, view);
        ASSERT_GE(r.mask[r.at(x0, y)], 64);
        ASSERT_GE(r.mask[r.at(x1 - 1, y)], 64);
        // Expected: bin centres (b + 0.5) / f inside the visible U range of the row (Eq. 5-7).
        const float ua = r.u[r.at(x0, y)], ub = r.u[r.at(x1 - 1, y)];
        const int expected = int(std::floor(ub * f - 0.5f) - std::ceil(ua * f - 0.5f)) + 1;
        const int count = dark_runs(r, y, x0, x1);
        std::printf("[ hatching ] f = %4.1f: %d strokes over U in [%.3f, %.3f] (expected %d)\n", f,
                    count, ua, ub, expected);
        EXPECT_NEAR(count, expected, 1);
        fs.push_back(f);
        counts.push_back(count);
    }
    // Linear through the origin: count / f constant (the visible U length) within 1 stroke.
    const double length = counts.back() / fs.back();
    for (std::size_t i = 0; i < fs.size(); ++i) {
        EXPECT_NEAR(counts[i], length * fs[i], 1.0) << "f = " << fs[i];
    }
    EXPECT_EQ(runner.validation_messages(), 0u);
}

TEST(CompositeVk, HatchingLengthLimitsStrokesToTheContour) {
    CompositeRunner runner;
    CompositeView view;
    CompositeParams p = plain(ramus::passes::kStyleHatching);
    p.hatching.layers = 1;
    p.hatching.tilt = 0.0f;
    p.hatching.length_variation = 0.0f;
    p.hatching.width_variation = 0.0f;
    p.hatching.width = 0.1f;
    p.hatching.length = 0.3f; // world units of V (the tube's centre has V ~ 1)
    p.hatching.falloff = 2.0f;
    p.hatching.ink = 1.0f;
    const CompositeResult r = runner.run(horizontal_tube(), p, view);
    const int centre = view.height / 2, edge = view.height / 2 - 96;
    const int near_edge = dark_runs(r, edge, 4, view.width - 4);
    const int at_centre = dark_runs(r, centre, 4, view.width - 4);
    std::printf("[ hatching length ] strokes near the contour %d, at the centre %d\n", near_edge,
                at_centre);
    EXPECT_GE(near_edge, 10);
    EXPECT_EQ(at_centre, 0);
    EXPECT_EQ(runner.validation_messages(), 0u);
}

namespace {

/// Two vertical tubes of radius 1: near at distance 10 (screen left), far at 16 (screen right).
CompositeScene two_tubes() {
    CompositeScene s;
    s.add_cylinder({-2.0f, -30.0f, 0.0f}, {-2.0f, 30.0f, 0.0f}, 1.0f, 96, 24);
    s.add_cylinder({3.0f, -30.0f, -6.0f}, {3.0f, 30.0f, -6.0f}, 1.0f, 96, 24);
    return s;
}

constexpr float kTwoTubeTanHalfFovY = 0.48f; // the near tube is ~50 px wide

CompositeView two_tube_view() {
    CompositeView v;
    v.width = 480;
    v.height = 240;
    v.depth_ref = 12.0f;
    v.fovy = 2.0f * std::atan(kTwoTubeTanHalfFovY);
    v.extrusion = 0.04f; // ~1 px
    return v;
}

/// First and last surface columns of the tube whose surface covers column x on row y.
std::pair<int, int> surface_span(const CompositeResult& r, int y, int x) {
    int a = x, b = x;
    while (a > 0 && r.mask[r.at(a - 1, y)] == 128) {
        --a;
    }
    while (b + 1 < r.width && r.mask[r.at(b + 1, y)] == 128) {
        ++b;
    }
    return {a, b};
}

} // namespace

TEST(CompositeVk, GlowRadiusLargerForTheNearerTube) {
    CompositeRunner runner;
    const CompositeView view = two_tube_view();
    CompositeParams p = plain(ramus::passes::kStyleGlow);
    p.glow_radius = 10.0f;
    p.glow_colour = {0.0f, 0.0f, 0.0f};
    const CompositeResult r = runner.run(two_tubes(), p, view);
    const int y = view.height / 2;
    // Tube centres on screen: x_ndc = X / (Z tan_half_fov_x).
    const float tx = kTwoTubeTanHalfFovY * float(view.width) / float(view.height);
    const int near_x = int((1.0f - 2.0f / (10.0f * tx)) * 0.5f * view.width);
    const int far_x = int((1.0f + 3.0f / (16.0f * tx)) * 0.5f * view.width);
    ASSERT_EQ(r.mask[r.at(near_x, y)], 128);
    ASSERT_EQ(r.mask[r.at(far_x, y)], 128);
    const auto near_span = surface_span(r, y, near_x);
    const auto far_span = surface_span(r, y, far_x);
    // Glow extent on the outer sides: background pixels darker than the background, counted from
    // the silhouette (contour pixels included).
    auto extent = [&](int from, int step) {
        int n = 0;
        for (int x = from + step; x >= 0 && x < r.width; x += step) {
            if (luminance(r, r.at(x, y)) > 0.995f) {
                break;
            }
            ++n;
        }
        return n;
    };
    const int near_glow = extent(near_span.first, -1);
    const int far_glow = extent(far_span.second, +1);
    // Silhouette depths: the tangent points, (z0^2 - r^2) / z0.
    const float near_d = (100.0f - 1.0f) / 10.0f, far_d = (256.0f - 1.0f) / 16.0f;
    const float near_expected = 10.0f * std::pow(12.0f / near_d, 3.0f);
    const float far_expected = 10.0f * std::pow(12.0f / far_d, 3.0f);
    std::printf("[ glow ] near tube %d px (expected %.1f), far tube %d px (expected %.1f)\n",
                near_glow, near_expected, far_glow, far_expected);
    EXPECT_GT(near_glow, 2 * far_glow);
    EXPECT_NEAR(near_glow, near_expected, 2.0f);
    EXPECT_NEAR(far_glow, far_expected, 2.0f);
    EXPECT_EQ(runner.validation_messages(), 0u);
}

TEST(CompositeVk, ChromaDepthHueOrdersByDepth) {
    CompositeRunner runner;
    const CompositeView view = two_tube_view();
    CompositeParams p = plain(ramus::passes::kStyleContour);
    p.contour.width = 5.0f;
    p.contour.chroma_depth = true;
    p.contour.near_depth = 8.0f;
    p.contour.far_depth = 18.0f;
    const CompositeResult r = runner.run(two_tubes(), p, view);
    const int y = view.height / 2;
    // Margin pixels of each tube's outer side on the middle rows (near: left silhouette, far:
    // right silhouette), two pixels inside; expected hue = 240 (depth - near) / (far - near)
    // degrees (style_chroma_depth).
    double hue_sum[2] = {0, 0}, err_max[2] = {0, 0};
    int n[2] = {0, 0};
    for (int yy = y - 20; yy <= y + 20; ++yy) {
        for (int x = 1; x + 1 < r.width; ++x) {
            const std::size_t i = r.at(x, yy);
            const int tube = x < 240 ? 0 : 1; // the near tube's centre is at x ~ 190
            const bool edge = r.mask[i] == 128 && r.mask[tube == 0 ? i - 1 : i + 1] != 128;
            if (!edge) {
                continue;
            }
            const std::size_t m = tube == 0 ? i + 2 : i - 2; // inside the 5 px margin
            const float h = hue(r, m);
            const float expected = 240.0f * std::clamp((r.depth[m] - 8.0f) / 10.0f, 0.0f, 1.0f);
            hue_sum[tube] += h;
            err_max[tube] = std::max(err_max[tube], double(std::abs(h - expected)));
            ++n[tube];
        }
    }
    ASSERT_GT(n[0], 30);
    ASSERT_GT(n[1], 30);
    const double near_hue = hue_sum[0] / n[0], far_hue = hue_sum[1] / n[1];
    std::printf(
        "[ chroma-depth ] near hue %.1f deg (max err %.1f), far hue %.1f deg (max err %.1f)\n",
        near_hue, err_max[0], far_hue, err_max[1]);
    EXPECT_LT(near_hue + 60.0, far_hue);
    EXPECT_LT(err_max[0], 12.0);
    EXPECT_LT(err_max[1], 12.0);
    EXPECT_EQ(runner.validation_messages(), 0u);
}

namespace {

/// Margin pixels (black) on column x from the upper silhouette inwards.
int margin_run(const CompositeResult& r, int x) {
    int y = 0;
    while (y < r.height && r.mask[r.at(x, y)] != 128) {
        ++y;
    }
    int n = 0;
    while (y < r.height && r.mask[r.at(x, y)] == 128 && luminance(r, r.at(x, y)) < 0.5f) {
        ++n;
        ++y;
    }
    return n;
}

} // namespace

TEST(CompositeVk, ContourMarginHasTheRequestedWidth) {
    CompositeRunner runner;
    CompositeView view;
    for (float width : {3.0f, 6.0f, 12.0f}) {
        CompositeParams p = plain(ramus::passes::kStyleContour);
        p.contour.chroma_depth = false;
        p.contour.colour = {0.0f, 0.0f, 0.0f};
        p.contour.width = width;
        const CompositeResult r = runner.run(horizontal_tube(), p, view);
        for (int x : {40, 160, 280}) {
            const int run = margin_run(r, x);
            std::printf("[ margin ] screen width %.0f px: column %d has %d px\n", width, x, run);
            EXPECT_NEAR(run, width, 1.0f);
        }
    }
    // World width: 0.1 world units at the silhouette's depth (d_p = 2 tan(fovy/2) / h * z).
    CompositeParams p = plain(ramus::passes::kStyleContour);
    p.contour.chroma_depth = false;
    p.contour.colour = {0.0f, 0.0f, 0.0f};
    p.contour.world_width = true;
    p.contour.width = 0.1f;
    const CompositeResult r = runner.run(horizontal_tube(), p, view);
    const float dp = 2.0f * 0.1206f / float(view.height) * (99.0f / 10.0f);
    const int run = margin_run(r, 160);
    std::printf("[ margin ] world width 0.1: %d px (expected %.1f)\n", run, 0.1f / dp);
    EXPECT_NEAR(run, 0.1f / dp, 1.0f);
    EXPECT_EQ(runner.validation_messages(), 0u);
}

TEST(CompositeVk, EveryStyleRendersValidationClean) {
    CompositeRunner runner;
    const CompositeView view = two_tube_view();
    for (std::uint32_t bit = 0; bit < 11; ++bit) {
        CompositeParams p;
        p.styles = 1u << bit;
        p.contour.near_depth = 8.0f;
        p.contour.far_depth = 18.0f;
        p.contour.dashed = true;
        p.contour.arrows = true;
        p.contour.dash_follows_scalar = true;
        p.u_max = 60.0f;
        const CompositeResult r = runner.run(two_tubes(), p, view);
        // The surface must not be uniformly the background colour.
        std::size_t differs = 0;
        for (std::size_t i = 0; i < r.mask.size(); ++i) {
            differs += r.mask[i] == 128 && luminance(r, i) < 0.97f;
        }
        EXPECT_GT(differs, 1000u) << "style bit " << bit;
    }
    EXPECT_EQ(runner.validation_messages(), 0u);
}

TEST(CompositeVk, RejectsInvalidParameters) {
    CompositeParams p;
    p.hatching.layers = 0;
    EXPECT_THROW(ramus::passes::validate_composite_params(p), ramus::engine::Error);
    p = CompositeParams{};
    p.contour.far_depth = p.contour.near_depth;
    EXPECT_THROW(ramus::passes::validate_composite_params(p), ramus::engine::Error);
    p = CompositeParams{};
    p.hatching.frequency = std::nanf("");
    EXPECT_THROW(ramus::passes::validate_composite_params(p), ramus::engine::Error);
    EXPECT_NO_THROW(ramus::passes::validate_composite_params(CompositeParams{}));
}

namespace {

/// Two crossing tubes of radius 1: the near one horizontal at distance 10, the far one vertical
/// at distance 16 (behind it).
CompositeScene crossing_tubes() {
    CompositeScene s;
    s.add_cylinder({-30.0f, 0.0f, 0.0f}, {30.0f, 0.0f, 0.0f}, 1.0f, 96, 24);
    s.add_cylinder({0.0f, -30.0f, -6.0f}, {0.0f, 30.0f, -6.0f}, 1.0f, 96, 24);
    return s;
}

} // namespace

// Paper Fig. 6 scene with contour margins: the farther tube (depth 16) must keep its margin on
// both sides, above, below and next to the nearer tube. With a world extrusion fixed for the camera
// distance (min_extrusion_px = 0, the former behaviour) its contour quads were thinner than a pixel
// and the margin was missing along whole silhouettes.
TEST(CompositeVk, CrossingTubesKeepTheirMarginsOnBothSides) {
    CompositeRunner runner;
    CompositeView view = two_tube_view();
    CompositeParams p = plain(ramus::passes::kStyleContour);
    p.contour.chroma_depth = false;
    p.contour.colour = {0.0f, 0.0f, 0.0f};
    p.contour.width = 4.0f;
    const CompositeResult r = runner.run(crossing_tubes(), p, view);
    // Rows above and below the near tube: the far tube's left and right margins.
    for (int y : {30, 60, 88, 152, 180, 210}) {
        int left = 0, right = 0;
        const int cx = view.width / 2;
        int a = cx, b = cx;
        while (a > 0 && r.mask[r.at(a - 1, y)] != 0) {
            --a;
        }
        while (b + 1 < r.width && r.mask[r.at(b + 1, y)] != 0) {
            ++b;
        }
        for (int x = a; x <= b; ++x) {
            if (r.mask[r.at(x, y)] == 128 && luminance(r, r.at(x, y)) < 0.5f) {
                (x < cx ? left : right) += 1;
            }
        }
        if (std::getenv("RAMUS_CROSSING_DEBUG")) {
            for (int x = a - 3; x <= b + 3; ++x) {
                std::printf("%d:%d/%.2f ", x, r.mask[r.at(x, y)], r.depth[r.at(x, y)]);
            }
            std::printf("\n");
        }
        std::printf(
            "[ crossing ] row %d: far tube columns %d..%d, margin %d px left, %d px right\n", y, a,
            b, left, right);
        EXPECT_NEAR(left, 4, 1) << "row " << y;
        EXPECT_NEAR(right, 4, 1) << "row " << y;
    }
    EXPECT_EQ(runner.validation_messages(), 0u);
}

// The scalar legend's labels (the project's 3x5 font, shaders/common/style_font.glsl): max, mid
// and min to the left of the bar; each label's ink spans exactly its text's width (4 px per
// character less the last gap) and the font's 5 rows, so the three different strings are told
// apart by their extents.
TEST(CompositeVk, LegendLabelsShowMinMidMax) {
    using ramus::passes::legend_label;
    EXPECT_EQ(legend_label(-2.5f), "-2.5");
    EXPECT_EQ(legend_label(1500.0f), "1.5E+03");
    EXPECT_EQ(legend_label(748.75f), "749");
    EXPECT_EQ(legend_label(0.001978f), "0.00198");
    EXPECT_EQ(legend_label(-1.234e-5f), "-1.2E-05");
    EXPECT_EQ(ramus::passes::legend_label_codes(-2.5f), 0xffff5a2bu); // '-' '2' '.' '5'
    CompositeRunner runner;
    CompositeView view; // 320x240: font pixels of 1 screen pixel
    CompositeParams p = plain(ramus::passes::kStyleScalar);
    p.scalar_min = -2.5f;
    p.scalar_max = 1500.0f;
    const CompositeResult r = runner.run(horizontal_tube(), p, view);
    const int x0 = 320 - 12 - 8, right = x0 - 3, y0 = 48, y1 = 192;
    const int centres[3] = {y0, (y0 + y1) / 2, y1 - 1};
    const int chars[3] = {7, 3, 4};
    for (int i = 0; i < 3; ++i) {
        int xa = 1 << 20, xb = -1, ya = 1 << 20, yb = -1;
        for (int y = centres[i] - 6; y <= centres[i] + 6; ++y) {
            for (int x = right - 40; x < right + 2; ++x) {
                const std::size_t k = 4 * r.at(x, y);
                if (r.rgba[k] == 0 && r.rgba[k + 1] == 0 && r.rgba[k + 2] == 0) { // the ink
                    xa = std::min(xa, x);
                    xb = std::max(xb, x);
                    ya = std::min(ya, y);
                    yb = std::max(yb, y);
                }
            }
        }
        std::printf("[ legend ] label %d: ink x %d..%d, y %d..%d\n", i, xa, xb, ya, yb);
        EXPECT_EQ(xb, right - 1) << "label " << i << " is right-aligned";
        EXPECT_EQ(xb - xa + 1, 4 * chars[i] - 1) << "label " << i;
        EXPECT_EQ(yb - ya + 1, 5) << "label " << i;
    }
    EXPECT_EQ(runner.validation_messages(), 0u);
}

// The frame covers only the screen region of the mesh's vertices (frame::screen_region) in the
// JFA and the composite when nothing draws on the background. Two views: a bent tube well inside
// the frame (the region a part of it) and one reaching past the frame's left edge (the region
// clamped). Every surface and contour pixel of the raster (the full-frame class mask) lies inside
// the region, every surface pixel is composited (shaded red, not the white background) and every
// pixel outside the region is the background.
TEST(CompositeVk, ScreenRegionHoldsEverythingDrawn) {
    CompositeRunner runner;
    CompositeScene scene;
    scene.add_cylinder({-3.0f, -1.0f, 0.0f}, {0.0f, 1.5f, -2.0f}, 0.6f, 48, 12);
    scene.add_cylinder({0.0f, 1.5f, -2.0f}, {2.5f, -0.5f, 1.0f}, 0.4f, 48, 12, 4.5f);
    std::vector<glm::vec3> positions;
    for (const auto& v : scene.vertices) {
        positions.emplace_back(v.position[0], v.position[1], v.position[2]);
    }
    struct Case {
        glm::vec3 eye, target;
        bool clamped_left;
    };
    for (const Case c : {Case{{0.0f, 0.0f, 40.0f}, {0.0f, 0.0f, 0.0f}, false},
                         Case{{1.0f, 0.0f, 24.0f}, {1.0f, 0.0f, 0.0f}, true}}) {
        CompositeView view;
        view.eye = c.eye;
        view.target = c.target;
        view.depth_ref = glm::length(c.eye - c.target);
        view.min_extrusion_px = 3.0f;
        const float aspect = float(view.width) / float(view.height);
        ramus::engine::CameraMatrices cam;
        cam.view = glm::lookAt(view.eye, view.target, view.up);
        cam.projection = glm::perspectiveRH_ZO(view.fovy, aspect, 0.1f, 200.0f);
        cam.projection[1][1] *= -1.0f;
        cam.eye = view.eye;
        cam.near_plane = 0.1f;
        cam.tan_half_fov_y = std::tan(0.5f * view.fovy);
        cam.tan_half_fov_x = cam.tan_half_fov_y * aspect;
        const ramus::engine::PixelRegion region = ramus::frame::screen_region(
            positions, cam, {std::uint32_t(view.width), std::uint32_t(view.height)},
            view.min_extrusion_px);
        ASSERT_FALSE(region.whole_frame());
        const double area = double(region.width) * region.height / (view.width * view.height);
        std::printf("[ region ] eye z %.0f: %d,%d %ux%u (%.0f%% of the frame)\n", c.eye.z, region.x,
                    region.y, region.width, region.height, 100.0 * area);
        EXPECT_LT(area, 0.8);
        EXPECT_EQ(region.x == 0, c.clamped_left);

        CompositeParams p = plain(ramus::passes::kStyleHatching | ramus::passes::kStyleContour |
                                  ramus::passes::kStyleIsolines);
        p.shading = true;
        p.base_colour = {0.7f, 0.2f, 0.1f};
        p.contour.width = 3.0f;
        p.hatching.frequency = 3.0f;
        const CompositeResult r = runner.run(scene, p, view, &cam);
        int covered = 0, outside = 0, blank_surface = 0, drawn_outside = 0, left_edge = 0;
        for (int y = 0; y < r.height; ++y) {
            for (int x = 0; x < r.width; ++x) {
                const std::size_t i = r.at(x, y);
                const bool background = r.rgba[4 * i] == 255 && r.rgba[4 * i + 1] == 255 &&
                                        r.rgba[4 * i + 2] == 255 && r.rgba[4 * i + 3] == 255;
                const bool inside = x >= region.x && y >= region.y &&
                                    x < region.x + int(region.width) &&
                                    y < region.y + int(region.height);
                const bool structure = r.mask[i] != 0; // surface (128) or contour (255)
                covered += structure;
                outside += structure && !inside;
                blank_surface += r.mask[i] == 128 && background;
                drawn_outside += !inside && !background;
                left_edge += structure && x == 0;
            }
        }
        std::printf("[ region ] %d structure pixels, %d outside the region, %d surface pixels "
                    "left blank, %d pixels drawn outside, %d on the left edge\n",
                    covered, outside, blank_surface, drawn_outside, left_edge);
        EXPECT_GT(covered, 2000);
        EXPECT_EQ(outside, 0);
        EXPECT_EQ(blank_surface, 0);
        EXPECT_EQ(drawn_outside, 0);
        EXPECT_EQ(left_edge > 0, c.clamped_left);
    }
    EXPECT_EQ(runner.validation_messages(), 0u);
}
