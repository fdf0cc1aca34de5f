// Screen-space V end to end from uploaded mask/depth images (lavapipe, validation on): paper
// Fig. 6 (crossing tubes), the world-space scale of Eq. 4 for perspective and orthographic
// cameras, the depth-aware background (paper 4.2) and re-creation of the images on resize.
#include "engine/image/exact_edt.h"
#include "engine/image/tube_scene.h"
#include "tests/passes/jfa_vk_test_util.h"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

namespace img = ramus::engine::image;
using ramus::passes::JfaParams;

namespace {

/// A cylinder of radius r with its axis along x at depth z0 (camera at the origin looking down
/// -z), ray cast per pixel centre. Perspective with vertical field of view fovy, or orthographic
/// showing view_height world units. The contour is drawn as the contour geometry pass draws it:
/// the uncovered pixels just outside the silhouette, at the silhouette's depth (perspective: the
/// tangent points at (z0^2 - r^2) / z0; orthographic: the axis depth).
struct Cylinder {
    int w, h;
    std::vector<std::uint8_t> mask;
    std::vector<float> depth;
};

Cylinder ray_cast_cylinder(int w, int h, float r, float z0, bool perspective, float fovy,
                           float view_height) {
    Cylinder c{w, h, std::vector<std::uint8_t>(std::size_t(w) * h, 0),
               std::vector<float>(std::size_t(w) * h, 0.0f)};
    std::vector<std::uint8_t> hit(c.mask.size(), 0);
    const double t = std::tan(0.5 * fovy);
    for (int y = 0; y < h; ++y) {
        // Screen y up = world y up; pixel rows go down.
        const double ndc = (h * 0.5 - (y + 0.5)) / (h * 0.5);
        for (int x = 0; x < w; ++x) {
            double depth = 0.0;
            if (perspective) {
                const double v = ndc * t; // ray (u, v, -1)
                const double disc = double(z0) * z0 - (v * v + 1.0) * (double(z0) * z0 - r * r);
                if (disc < 0.0) {
                    continue;
                }
                depth = (z0 - std::sqrt(disc)) / (v * v + 1.0); // t along (u, v, -1): depth
            } else {
                const double yw = ndc * view_height * 0.5;
                if (std::abs(yw) >= r) {
                    continue;
                }
                depth = z0 - std::sqrt(double(r) * r - yw * yw);
            }
            const std::size_t i = std::size_t(y) * w + x;
            hit[i] = 1;
            c.depth[i] = float(depth);
        }
    }
    const float silhouette_depth = perspective ? (z0 * z0 - r * r) / z0 : z0;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const std::size_t i = std::size_t(y) * w + x;
            if (hit[i]) {
                c.mask[i] = 128;
            } else if ((y > 0 && hit[i - w]) || (y < h - 1 && hit[i + w])) {
                c.mask[i] = 255;
                c.depth[i] = silhouette_depth;
            }
        }
    }
    return c;
}

void check_cylinder_scale(bool perspective) {
    ramus::test::VRunner runner;
    const int w = 160, h = 240;
    const float r = 1.0f, z0 = 10.0f;
    const float fovy = 2.0f * std::atan(0.1206f); // radius ~100 px on screen
    const float view_height = 2.4f;               // orthographic: 100 px per unit
    const Cylinder c = ray_cast_cylinder(w, h, r, z0, perspective, fovy, view_height);
    const auto scale = perspective ? ramus::passes::perspective_pixel_scale(fovy, h)
                                   : ramus::passes::orthographic_pixel_scale(view_height, h);
    JfaParams p;
    p.depth_ref = z0;
    const auto f = runner.run(w, h, c.mask, c.depth, p, scale);
    float vmax = 0.0f;
    for (std::size_t i = 0; i < c.mask.size(); ++i) {
        if (c.mask[i] == 255) {
            EXPECT_EQ(f.v[i], 0.0f);
        } else if (c.mask[i] == 128) {
            ASSERT_TRUE(std::isfinite(f.v[i]));
            vmax = std::max(vmax, f.v[i]);
        }
    }
    std::printf("[ %s cylinder r = 1 ] max V = %.4f\n",
                perspective ? "perspective" : "orthographic", vmax);
    EXPECT_NEAR(vmax, r, 0.02f * r);
    runner.expect_validation_clean();
}

} // namespace

TEST(VVk, CylinderMaxVEqualsRadiusPerspective) {
    check_cylinder_scale(true);
}
TEST(VVk, CylinderMaxVEqualsRadiusOrthographic) {
    check_cylinder_scale(false);
}

// Paper Fig. 6: a near vertical tube crosses a far horizontal one; no pixel of the far tube may
// refer to the near tube's contour. Without the filter (what the paper's Fig. 6 left shows) many
// would: the test checks the scene really is the adversarial one.
TEST(VVk, FarTubeNeverTakesNearContour) {
    ramus::test::VRunner runner;
    const int w = 200, h = 160;
    const std::vector<img::Tube> tubes = {
        {10, 80, 190, 80, 30, 12.0f, 12.0f}, // far, horizontal
        {100, 5, 100, 155, 14, 6.0f, 6.0f},  // near, vertical
    };
    const img::TubeScene s = img::rasterize_tubes(w, h, tubes, 0.02f);
    JfaParams p;
    p.depth_ref = 10.0f;
    const auto f = runner.run(s, p);
    std::size_t far_pixels = 0, violations = 0, near_would_win = 0;
    for (std::size_t i = 0; i < s.owner.size(); ++i) {
        if (s.owner[i] != 0 || s.classes[i] != img::PixelClass::Surface) {
            continue;
        }
        ++far_pixels;
        ASSERT_TRUE(f.has_seed(i));
        violations += s.owner[f.seed_index(i)] == 1;
    }
    // Unfiltered reference: how many far-tube pixels are nearer to the near tube's contour.
    std::vector<std::uint8_t> near_seeds(s.mask.size()), far_seeds(s.mask.size());
    for (std::size_t i = 0; i < s.mask.size(); ++i) {
        near_seeds[i] = s.mask[i] == 255 && s.owner[i] == 1;
        far_seeds[i] = s.mask[i] == 255 && s.owner[i] == 0;
    }
    const auto dn = img::exact_edt(w, h, near_seeds);
    const auto df = img::exact_edt(w, h, far_seeds);
    for (std::size_t i = 0; i < s.owner.size(); ++i) {
        if (s.owner[i] == 0 && s.classes[i] == img::PixelClass::Surface) {
            near_would_win += dn.distance2[i] < df.distance2[i];
        }
    }
    std::printf("[ Fig. 6 ] %zu far-tube pixels, %zu would take the near contour unfiltered, %zu "
                "do\n",
                far_pixels, near_would_win, violations);
    EXPECT_GT(near_would_win, 300u);
    EXPECT_EQ(violations, 0u);
    runner.expect_validation_clean();
}

// Paper 4.2: with d_c * d^a (a = 3) the nearer of two equally wide tubes owns more background.
TEST(VVk, NearerTubeOwnsMoreBackground) {
    ramus::test::VRunner runner;
    const int w = 240, h = 120;
    const std::vector<img::Tube> tubes = {
        {60, 10, 60, 110, 12, 5.0f, 5.0f},   // near
        {180, 10, 180, 110, 12, 8.0f, 8.0f}, // far
    };
    const img::TubeScene s = img::rasterize_tubes(w, h, tubes, 0.02f);
    auto count = [&](float a) {
        JfaParams p;
        p.exponent = a;
        p.depth_ref = 6.0f;
        const auto f = runner.run(s, p);
        std::size_t near = 0, far = 0;
        for (std::size_t i = 0; i < s.owner.size(); ++i) {
            if (s.classes[i] == img::PixelClass::Background && f.has_seed(i)) {
                (s.owner[f.seed_index(i)] == 0 ? near : far) += 1;
            }
        }
        return std::pair{near, far};
    };
    const auto [near3, far3] = count(3.0f);
    const auto [near0, far0] = count(0.0f);
    std::printf("[ background ] a=3: near %zu far %zu; a=0: near %zu far %zu\n", near3, far3, near0,
                far0);
    EXPECT_GT(near3, far3 + far3 / 2);
    // Symmetric scene: without the depth term the split is even (within a column).
    EXPECT_LE(std::abs(double(near0) - double(far0)), double(h) * 2);
    runner.expect_validation_clean();
}

// Resize: the same graph re-declared at a new size re-creates its images and matches a fresh
// graph at that size bit for bit.
TEST(VVk, ResizeMatchesFreshRender) {
    ramus::test::VRunner runner;
    ramus::engine::RenderGraph graph(runner.backend());
    JfaParams p;
    p.depth_ref = 10.0f;
    const img::TubeScene a = img::rasterize_tubes(180, 120, img::demo_tubes(180, 120), 0.02f);
    const img::TubeScene b = img::rasterize_tubes(250, 170, img::demo_tubes(250, 170), 0.02f);
    const auto scale = ramus::passes::perspective_pixel_scale(0.7f, 170);
    runner.run(a, p, ramus::passes::perspective_pixel_scale(0.7f, 120), &graph);
    const auto resized = runner.run(b, p, scale, &graph);
    EXPECT_EQ(graph.frame_extent().width, 250u);
    EXPECT_EQ(graph.frame_extent().height, 170u);
    const auto fresh = runner.run(b, p, scale);
    EXPECT_EQ(resized.seeds, fresh.seeds);
    EXPECT_EQ(resized.v, fresh.v);
    runner.expect_validation_clean();
}
