// The depth-aware JFA on lavapipe (validation on, any message fails) against exact CPU references:
// the Felzenszwalb-Huttenlocher EDT without depth filter, and the brute-force nearest eligible
// seed with the depth filter and the background metric.
#include "engine/core/error.h"
#include "engine/image/exact_edt.h"
#include "engine/image/filtered_nearest_seed.h"
#include "engine/image/tube_scene.h"
#include "tests/passes/jfa_vk_test_util.h"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <random>

namespace img = ramus::engine::image;
using ramus::passes::JfaParams;

namespace {

struct Accuracy {
    double wrong_fraction = 0.0;
    double max_error = 0.0; ///< pixels (or metric ratio - 1 for background)
    std::size_t pixels = 0;
};

/// Seeds: random contour-like strokes (short random walks) plus isolated points.
std::vector<std::uint8_t> random_seed_mask(int w, int h, unsigned seed) {
    std::mt19937 rng(seed);
    std::vector<std::uint8_t> mask(std::size_t(w) * h, 0);
    std::uniform_int_distribution<int> ux(0, w - 1), uy(0, h - 1), step(-1, 1);
    for (int s = 0; s < 12; ++s) {
        int x = ux(rng), y = uy(rng);
        for (int i = 0; i < 60; ++i) {
            mask[std::size_t(y) * w + x] = 255;
            x = std::clamp(x + step(rng), 0, w - 1);
            y = std::clamp(y + step(rng), 0, h - 1);
        }
    }
    for (int s = 0; s < 40; ++s) {
        mask[std::size_t(uy(rng)) * w + ux(rng)] = 255;
    }
    return mask;
}

Accuracy compare_with_edt(const ramus::test::VFrame& f, const std::vector<std::uint8_t>& mask) {
    std::vector<std::uint8_t> seeds(mask.size());
    for (std::size_t i = 0; i < mask.size(); ++i) {
        seeds[i] = mask[i] == 255;
    }
    const img::EdtResult ref = img::exact_edt(f.width, f.height, seeds);
    Accuracy a;
    std::size_t wrong = 0;
    for (std::size_t i = 0; i < mask.size(); ++i) {
        EXPECT_TRUE(f.has_seed(i));
        if (!f.has_seed(i)) {
            continue;
        }
        EXPECT_TRUE(seeds[f.seed_index(i)]) << "pixel " << i << " refers to a non-seed";
        const double err = f.seed_distance(i) - std::sqrt(double(ref.distance2[i]));
        EXPECT_GE(err, -1e-4);
        if (err > 1e-4) {
            ++wrong;
            a.max_error = std::max(a.max_error, err);
        }
    }
    a.pixels = mask.size();
    a.wrong_fraction = double(wrong) / double(mask.size());
    return a;
}

/// Compares with the brute-force filtered reference: surface pixels by distance, background by
/// the metric d_c * d^a (relative error), contour pixels must be their own seed.
Accuracy compare_filtered(const ramus::test::VFrame& f, const img::TubeScene& s, float a_exp,
                          bool background) {
    const img::FilteredSeedResult ref =
        img::filtered_nearest_seed(s.width, s.height, s.classes, s.depth, a_exp);
    Accuracy acc;
    std::size_t wrong = 0, counted = 0;
    for (std::size_t i = 0; i < s.classes.size(); ++i) {
        const img::PixelClass c = s.classes[i];
        if (c == img::PixelClass::Contour) {
            EXPECT_EQ(f.seed_index(i), i);
            continue;
        }
        if ((c == img::PixelClass::Background) != background) {
            continue;
        }
        ++counted;
        if (ref.nearest[i] < 0) {
            EXPECT_FALSE(f.has_seed(i));
            continue;
        }
        if (!f.has_seed(i)) {
            ++wrong;
            acc.max_error = INFINITY;
            continue;
        }
        const std::size_t sj = f.seed_index(i);
        EXPECT_EQ(s.classes[sj], img::PixelClass::Contour);
        double err = 0.0;
        if (c == img::PixelClass::Surface) {
            EXPECT_GT(s.depth[sj], s.depth[i]) << "surface pixel took a nearer seed";
            err = f.seed_distance(i) - ref.distance[i];
        } else {
            const std::size_t rj = std::size_t(ref.nearest[i]);
            const double got = img::background_metric(f.seed_distance(i), s.depth[sj], a_exp);
            const double want = img::background_metric(ref.distance[i], s.depth[rj], a_exp);
            err = got / want - 1.0;
        }
        if (err > 1e-4) {
            ++wrong;
            acc.max_error = std::max(acc.max_error, err);
        }
    }
    acc.pixels = counted;
    acc.wrong_fraction = counted ? double(wrong) / double(counted) : 0.0;
    return acc;
}

} // namespace

// Plain JFA (exponent 0, no surface pixels: the depth filter never applies) against the exact
// EDT. LAVAPIPE.md: plain JFA 0.004-0.024% wrong / <= 1 px; JFA+1 <= 0.007%; JFA+2 <= 0.0013%.
TEST(JfaVk, MatchesExactEdtWithoutDepthFilter) {
    ramus::test::VRunner runner;
    const int w = 317, h = 211;
    std::vector<float> depth(std::size_t(w) * h, 5.0f);
    for (unsigned extra = 0; extra <= 2; ++extra) {
        Accuracy total;
        std::size_t wrong = 0, pixels = 0;
        for (unsigned seed = 1; seed <= 3; ++seed) {
            const auto mask = random_seed_mask(w, h, seed);
            JfaParams p;
            p.exponent = 0.0f;
            p.extra_passes = extra;
            const auto f = runner.run(w, h, mask, depth, p);
            EXPECT_EQ(f.steps, 9u + extra); // ceil(log2 317) = 9
            const Accuracy a = compare_with_edt(f, mask);
            wrong += std::size_t(std::llround(a.wrong_fraction * a.pixels));
            pixels += a.pixels;
            total.max_error = std::max(total.max_error, a.max_error);
        }
        const double rate = double(wrong) / double(pixels);
        std::printf("[ JFA+%u vs exact EDT ] wrong %.4f%% max error %.3f px (%zu px)\n", extra,
                    100.0 * rate, total.max_error, pixels);
        // Random strokes and isolated seeds are harder than contours: plain JFA misses by up to
        // ~2 px here (measured 0.0075% / 2.02 px, JFA+1 0.002% / 1.14 px, JFA+2 exact).
        EXPECT_LE(rate, extra == 0 ? 0.0005 : 0.0002);
        EXPECT_LE(total.max_error, extra == 0 ? 3.0 : (extra == 1 ? 1.5 : 1.0));
    }
    runner.expect_validation_clean();
}

// Depth filter and background metric against the brute-force reference on tube scenes with
// crossings (the adversarial case for the filtered JFA: rejected seeds block propagation).
TEST(JfaVk, MatchesFilteredReferenceOnTubes) {
    ramus::test::VRunner runner;
    const int w = 240, h = 180;
    const auto tubes = img::demo_tubes(w, h);
    const img::TubeScene s = img::rasterize_tubes(w, h, tubes, 0.02f);
    for (unsigned extra = 0; extra <= 2; extra += 2) {
        JfaParams p;
        p.extra_passes = extra;
        p.depth_ref = 10.0f;
        const auto f = runner.run(s, p);
        const Accuracy surf = compare_filtered(f, s, 3.0f, false);
        const Accuracy bg = compare_filtered(f, s, 3.0f, true);
        std::printf("[ JFA+%u filtered ] surface wrong %.4f%% max %.3f px; background wrong "
                    "%.4f%% max metric error %.4f\n",
                    extra, 100.0 * surf.wrong_fraction, surf.max_error, 100.0 * bg.wrong_fraction,
                    bg.max_error);
        // Measured: surface 0.058% / 0.44 px, background 0.24% (JFA+2: 0.08%) / 0.4% metric.
        EXPECT_LE(surf.wrong_fraction, 0.003);
        EXPECT_LE(surf.max_error, 2.0);
        EXPECT_LE(bg.wrong_fraction, 0.005);
        EXPECT_LE(bg.max_error, 0.05);
    }
    runner.expect_validation_clean();
}

// The cap and region of the engine's default mode: inside the cap, as exact as the full JFA
// (both against the brute-force filtered reference); outside the region nothing gets a seed.
TEST(JfaVk, CappedRegionMatchesReferenceInsideRange) {
    ramus::test::VRunner runner;
    const int w = 256, h = 160;
    const auto tubes = img::demo_tubes(w, h);
    const img::TubeScene s = img::rasterize_tubes(w, h, tubes, 0.02f);
    const auto ref = img::filtered_nearest_seed(w, h, s.classes, s.depth, 3.0f);
    JfaParams full;
    full.depth_ref = 10.0f;
    const auto f_full = runner.run(s, full);
    JfaParams capped = full;
    capped.max_distance_px = 12;
    capped.region = {10, 6, 230, 150};
    const auto f = runner.run(s, capped);
    EXPECT_LT(f.steps, f_full.steps);
    std::size_t compared = 0, wrong_capped = 0, wrong_full = 0;
    for (std::size_t i = 0; i < s.classes.size(); ++i) {
        const int x = int(i % w), y = int(i / w);
        const bool inside = x >= 10 && y >= 6 && x < 240 && y < 156;
        if (!inside) {
            EXPECT_TRUE(!f.has_seed(i) || s.classes[i] == img::PixelClass::Contour);
            continue;
        }
        if (s.classes[i] != img::PixelClass::Surface || ref.nearest[i] < 0 ||
            ref.distance[i] > 12.0f) {
            continue;
        }
        ++compared;
        wrong_capped += !f.has_seed(i) || f.seed_distance(i) > ref.distance[i] + 1e-4f;
        wrong_full += !f_full.has_seed(i) || f_full.seed_distance(i) > ref.distance[i] + 1e-4f;
    }
    std::printf("[ capped 12 px ] wrong %zu / full JFA wrong %zu of %zu surface pixels within the "
                "cap\n",
                wrong_capped, wrong_full, compared);
    EXPECT_GT(compared, 1000u);
    EXPECT_LE(double(wrong_capped) / double(compared), 0.005);
    runner.expect_validation_clean();
}

// A verified cap that is too short: the device arms the full steps, so every surface pixel gets
// what the full JFA gives (against the brute-force reference); the same cap trusted loses the
// pixels beyond it, so the comparison can fail.
TEST(JfaVk, VerifiedCapTooShortRunsTheFullSteps) {
    ramus::test::VRunner runner;
    const int w = 256, h = 160;
    const img::TubeScene s = img::rasterize_tubes(w, h, img::demo_tubes(w, h), 0.02f);
    JfaParams full;
    full.extent = {w, h};
    full.depth_ref = 10.0f;
    JfaParams trusted = full;
    trusted.max_distance_px = 4; // K = 4: seeds within 7 px
    JfaParams verified = trusted;
    verified.verify_cap = true;
    ASSERT_EQ(ramus::passes::plan_jfa_fallback_steps(verified).size() % 2, 0u);
    const Accuracy a_full = compare_filtered(runner.run(s, full), s, 3.0f, false);
    const Accuracy a_trusted = compare_filtered(runner.run(s, trusted), s, 3.0f, false);
    const Accuracy a_verified = compare_filtered(runner.run(s, verified), s, 3.0f, false);
    std::printf(
        "[ cap 4 px ] surface wrong: full %.4f%%, trusted cap %.4f%%, verified cap %.4f%%\n",
        100.0 * a_full.wrong_fraction, 100.0 * a_trusted.wrong_fraction,
        100.0 * a_verified.wrong_fraction);
    EXPECT_GT(a_trusted.wrong_fraction, 0.01); // measured 2.4% (verified: 0.023%, full: 0.83%)
    EXPECT_LE(a_verified.wrong_fraction, std::max(0.003, a_full.wrong_fraction));
    EXPECT_LE(a_verified.max_error, 2.0);
    runner.expect_validation_clean();
}

// A verified cap long enough: the capped steps alone give the result (the full steps are
// recorded but not armed, so they change nothing).
TEST(JfaVk, VerifiedCapLongEnoughKeepsTheCappedResult) {
    ramus::test::VRunner runner;
    const int w = 256, h = 160;
    const img::TubeScene s = img::rasterize_tubes(w, h, img::demo_tubes(w, h), 0.02f);
    JfaParams trusted;
    trusted.extent = {w, h};
    trusted.depth_ref = 10.0f;
    trusted.max_distance_px = 100;
    trusted.region = {0, 0, 256, 160};
    JfaParams verified = trusted;
    verified.verify_cap = true;
    // K = 64 < 128 (the full top step): the cap drops one step, so a fallback is recorded.
    ASSERT_FALSE(ramus::passes::plan_jfa_fallback_steps(verified).empty());
    const auto f_trusted = runner.run(s, trusted);
    const auto f_verified = runner.run(s, verified);
    EXPECT_EQ(f_trusted.seeds, f_verified.seeds);
    runner.expect_validation_clean();
}

TEST(JfaVk, FallbackPlanIsEvenAndOnlyWhereTheCapDropsSteps) {
    JfaParams p;
    p.extent = {1024, 768};
    p.verify_cap = true;
    EXPECT_TRUE(ramus::passes::plan_jfa_fallback_steps(p).empty()); // no cap
    p.max_distance_px = 1000;                                       // K = 512: no step dropped
    EXPECT_TRUE(ramus::passes::plan_jfa_fallback_steps(p).empty());
    p.max_distance_px = 100;
    EXPECT_EQ(ramus::passes::plan_jfa_fallback_steps(p).size(), 10u);
    p.extent = {1920, 1080}; // 11 full steps, padded with a second k = 1
    const auto steps = ramus::passes::plan_jfa_fallback_steps(p);
    ASSERT_EQ(steps.size(), 12u);
    EXPECT_EQ(steps.front().step, 1024u);
    EXPECT_EQ(steps[10].step, 1u);
    EXPECT_EQ(steps[11].step, 1u);
    p.verify_cap = false;
    EXPECT_TRUE(ramus::passes::plan_jfa_fallback_steps(p).empty());
}

TEST(JfaVk, RejectsBadParams) {
    ramus::passes::JfaParams p;
    p.extent = {64, 64};
    p.extra_passes = 3;
    EXPECT_THROW(ramus::passes::plan_jfa_steps(p), ramus::engine::Error);
    p.extra_passes = 0;
    p.region = {60, 0, 10, 10};
    EXPECT_THROW(ramus::passes::plan_jfa_steps(p), ramus::engine::Error);
    p.region = {};
    p.exponent = -1.0f;
    EXPECT_THROW(ramus::passes::plan_jfa_steps(p), ramus::engine::Error);
    p.exponent = 3.0f;
    p.extent = {0, 64};
    EXPECT_THROW(ramus::passes::plan_jfa_steps(p), ramus::engine::Error);
}

TEST(JfaVk, PlanFollowsLog2AndCap) {
    ramus::passes::JfaParams p;
    p.extent = {1920, 1080};
    auto steps = ramus::passes::plan_jfa_steps(p);
    ASSERT_EQ(steps.size(), 11u); // ceil(log2 1920)
    EXPECT_EQ(steps.front().step, 1024u);
    EXPECT_EQ(steps.back().step, 1u);
    p.max_distance_px = 64; // 2K - 1 >= 64 -> K = 64 (reaches 127)
    steps = ramus::passes::plan_jfa_steps(p);
    EXPECT_EQ(steps.front().step, 64u);
    EXPECT_EQ(steps.size(), 7u);
    p.extra_passes = 2;
    steps = ramus::passes::plan_jfa_steps(p);
    ASSERT_EQ(steps.size(), 9u);
    EXPECT_EQ(steps[7].step, 2u);
    EXPECT_EQ(steps[8].step, 1u);
}

// Register blocking changes only which invocation computes a pixel, not the taps it sees.
TEST(JfaVk, BlockedStepsEqualOnePixelPerInvocation) {
    ramus::test::VRunner runner;
    const int w = 203, h = 157;
    const img::TubeScene s = img::rasterize_tubes(w, h, img::demo_tubes(w, h), 0.02f);
    JfaParams p;
    p.depth_ref = 10.0f;
    p.max_block = 1;
    const auto one = runner.run(s, p);
    p.max_block = 2;
    const auto blocked = runner.run(s, p);
    EXPECT_EQ(one.seeds, blocked.seeds);
    runner.expect_validation_clean();
}

// Degenerate sizes: one pixel, one row, one column (no steps, or one-dimensional blocking).
TEST(JfaVk, TinyFramesMatchExactEdt) {
    ramus::test::VRunner runner;
    for (const auto& [w, h] : {std::pair{1, 1}, {2, 1}, {1, 37}, {33, 2}, {64, 3}}) {
        std::vector<std::uint8_t> mask(std::size_t(w) * h, 0);
        mask[0] = 255;
        mask[mask.size() / 2] = 255;
        std::vector<float> depth(mask.size(), 2.0f);
        JfaParams p;
        p.exponent = 0.0f;
        p.extra_passes = 2;
        const auto f = runner.run(w, h, mask, depth, p);
        const Accuracy a = compare_with_edt(f, mask);
        EXPECT_EQ(a.wrong_fraction, 0.0) << w << "x" << h;
    }
    runner.expect_validation_clean();
}
