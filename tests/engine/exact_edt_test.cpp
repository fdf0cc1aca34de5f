// CPU references of the screen-space V: exact EDT (Felzenszwalb-Huttenlocher) against brute force,
// the depth-filtered nearest seed on hand-made cases, and PFM round trips.
#include "engine/core/error.h"
#include "engine/image/exact_edt.h"
#include "engine/image/filtered_nearest_seed.h"
#include "engine/image/pfm.h"
#include "engine/image/seed_image.h"
#include "engine/image/tube_scene.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <random>

namespace img = ramus::engine::image;

namespace {

std::uint32_t brute_d2(int w, int h, const std::vector<std::uint8_t>& seeds, int x, int y) {
    std::uint32_t best = img::kNoSeedDistance2;
    for (int sy = 0; sy < h; ++sy) {
        for (int sx = 0; sx < w; ++sx) {
            if (seeds[sy * w + sx]) {
                const std::uint32_t d = (sx - x) * (sx - x) + (sy - y) * (sy - y);
                best = std::min(best, d);
            }
        }
    }
    return best;
}

void check_edt_against_brute_force(int w, int h, double density, unsigned seed) {
    std::mt19937 rng(seed);
    std::bernoulli_distribution is_seed(density);
    std::vector<std::uint8_t> seeds(w * h);
    for (auto& s : seeds) {
        s = is_seed(rng) ? 1 : 0;
    }
    const img::EdtResult r = img::exact_edt(w, h, seeds);
    ASSERT_EQ(r.distance2.size(), seeds.size());
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const int i = y * w + x;
            const std::uint32_t expect = brute_d2(w, h, seeds, x, y);
            ASSERT_EQ(r.distance2[i], expect) << w << "x" << h << " at " << x << "," << y;
            if (expect == img::kNoSeedDistance2) {
                EXPECT_EQ(r.nearest[i], img::kNoSeed);
                continue;
            }
            const int n = r.nearest[i];
            ASSERT_GE(n, 0);
            ASSERT_TRUE(seeds[n]) << "nearest index is not a seed";
            const int nx = n % w, ny = n / w;
            EXPECT_EQ(std::uint32_t((nx - x) * (nx - x) + (ny - y) * (ny - y)), expect);
        }
    }
}

} // namespace

TEST(ExactEdt, MatchesBruteForceOnRandomSeeds) {
    unsigned s = 1;
    for (const auto& [w, h] : {std::pair{37, 23}, {64, 64}, {1, 50}, {50, 1}, {97, 13}}) {
        for (double density : {0.002, 0.02, 0.3}) {
            check_edt_against_brute_force(w, h, density, s++);
        }
    }
}

TEST(ExactEdt, SingleSeedAndNoSeed) {
    std::vector<std::uint8_t> seeds(20 * 10, 0);
    const auto empty = img::exact_edt(20, 10, seeds);
    for (std::size_t i = 0; i < seeds.size(); ++i) {
        EXPECT_EQ(empty.distance2[i], img::kNoSeedDistance2);
        EXPECT_EQ(empty.nearest[i], img::kNoSeed);
    }
    seeds[3 * 20 + 7] = 1;
    const auto one = img::exact_edt(20, 10, seeds);
    EXPECT_EQ(one.distance2[0], 7u * 7u + 3u * 3u);
    EXPECT_EQ(one.distance2[9 * 20 + 19], 12u * 12u + 6u * 6u);
    EXPECT_EQ(one.nearest[9 * 20 + 19], 3 * 20 + 7);
}

TEST(ExactEdt, RejectsBadSizes) {
    std::vector<std::uint8_t> seeds(10, 0);
    EXPECT_THROW(img::exact_edt(3, 3, seeds), ramus::engine::Error);
    EXPECT_THROW(img::exact_edt(0, 10, seeds), ramus::engine::Error);
}

// Paper Fig. 6 in miniature: a surface pixel of a farther segment lies next to the contour of a
// nearer segment; it must take the farther (own) contour even though the nearer one is closer.
TEST(FilteredNearestSeed, SurfaceSkipsNearerContour) {
    const int w = 9, h = 1;
    using C = img::PixelClass;
    std::vector<C> cls = {C::Contour, C::Surface, C::Surface, C::Surface,   C::Surface,
                          C::Surface, C::Contour, C::Surface, C::Background};
    // Pixels 0..5 belong to the far segment (depth 10, contour at 0 of depth 10.5); pixel 6 is the
    // contour of a near segment at depth 2.
    std::vector<float> depth = {10.5f, 10, 10, 10, 10, 10, 2.0f, 1.8f, 0};
    const auto r = img::filtered_nearest_seed(w, h, cls, depth);
    EXPECT_EQ(r.nearest[5], 0);
    EXPECT_FLOAT_EQ(r.distance[5], 5.0f);
    EXPECT_EQ(r.nearest[6], 6);
    EXPECT_EQ(r.distance[6], 0.0f);
    // Pixel 7 (depth 1.8) may take either contour: both are farther; 6 is nearest.
    EXPECT_EQ(r.nearest[7], 6);
    // Background pixel 8: distances 8 (depth 10.5) and 2 (depth 2): 2*8 < 8*1157.6.
    EXPECT_EQ(r.nearest[8], 6);
}

TEST(FilteredNearestSeed, BackgroundPrefersNearerContourByDepthWeight) {
    using C = img::PixelClass;
    // Seeds at x=0 (depth 1) and x=10 (depth 2); background pixel x in between. With a = 3 the
    // boundary is where x * 1 = (10 - x) * 8, x = 80/9 = 8.9: pixels 1..8 refer to x=0.
    std::vector<C> cls(11, C::Background);
    cls[0] = C::Contour;
    cls[10] = C::Contour;
    std::vector<float> depth(11, 0.0f);
    depth[0] = 1.0f;
    depth[10] = 2.0f;
    const auto r = img::filtered_nearest_seed(11, 1, cls, depth, 3.0f);
    for (int x = 1; x <= 8; ++x) {
        EXPECT_EQ(r.nearest[x], 0) << x;
    }
    EXPECT_EQ(r.nearest[9], 10);
    const auto plain = img::filtered_nearest_seed(11, 1, cls, depth, 0.0f);
    EXPECT_EQ(plain.nearest[6], 10);
}

TEST(FilteredNearestSeed, SurfaceWithNoEligibleSeed) {
    using C = img::PixelClass;
    std::vector<C> cls = {C::Contour, C::Surface};
    std::vector<float> depth = {1.0f, 5.0f};
    const auto r = img::filtered_nearest_seed(2, 1, cls, depth);
    EXPECT_EQ(r.nearest[1], -1);
    EXPECT_TRUE(std::isinf(r.distance[1]));
}

TEST(Pfm, RoundTripAndLayout) {
    const auto path = std::filesystem::temp_directory_path() / "ramus_pfm_test.pfm";
    const std::vector<float> px = {1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f}; // 3x2, top row 1 2 3
    img::write_pfm(path, 3, 2, px);
    std::ifstream in(path, std::ios::binary);
    std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string header = "Pf\n3 2\n-1.0\n"; // the plain header: no comment lines
    ASSERT_EQ(all.substr(0, header.size()), header);
    ASSERT_EQ(all.size(), header.size() + 6 * 4);
    float first = 0.0f;
    std::memcpy(&first, all.data() + header.size(), 4); // bottom row first, little endian host
    EXPECT_EQ(first, 4.0f);
    const img::FloatImage back = img::read_pfm(path);
    EXPECT_EQ(back.width, 3);
    EXPECT_EQ(back.height, 2);
    EXPECT_EQ(back.pixels, px);
    // Three channels: "PF", interleaved.
    const std::vector<float> rgb = {1, 2, 3, 4, 5, 6};
    img::write_pfm(path, 2, 1, rgb, 3);
    const img::FloatImage colour = img::read_pfm(path);
    EXPECT_EQ(colour.channels, 3);
    EXPECT_EQ(colour.pixels, rgb);
    std::filesystem::remove(path);
}

TEST(Pfm, RejectsMalformed) {
    const auto path = std::filesystem::temp_directory_path() / "ramus_pfm_bad.pfm";
    { std::ofstream(path) << "PF\n3 2\n-1.0\n"; }
    EXPECT_THROW(img::read_pfm(path), ramus::engine::Error);
    { std::ofstream(path) << "Pf\n3 2\n-1.0\nabc"; }
    EXPECT_THROW(img::read_pfm(path), ramus::engine::Error);
    std::filesystem::remove(path);
    EXPECT_THROW(img::write_pfm(path, 2, 2, std::vector<float>(3)), ramus::engine::Error);
}

TEST(SeedImage, DecodesPackedSeeds) {
    const std::vector<std::uint32_t> seeds = {0u | (0u << 16), img::kJfaNoSeed, 2u | (1u << 16),
                                              0u | (1u << 16), 1u | (1u << 16), 2u | (1u << 16)};
    const auto d = img::seed_distances(3, 2, seeds);
    EXPECT_EQ(d[0], 0.0f);
    EXPECT_TRUE(std::isinf(d[1]));
    EXPECT_FLOAT_EQ(d[2], 1.0f);
    EXPECT_EQ(d[4], 0.0f);
    EXPECT_THROW(img::seed_distances(2, 2, seeds), ramus::engine::Error);
    const std::vector<std::uint32_t> outside = {5u, 0u};
    EXPECT_THROW(img::seed_distances(2, 1, outside), ramus::engine::Error);
}

TEST(TubeScene, RingIsContourAndNearerTubeWins) {
    const std::vector<img::Tube> tubes = {{0, 10, 40, 10, 5, 10.0f, 10.0f},
                                          {20, 0, 20, 20, 3, 4.0f, 4.0f}};
    const img::TubeScene s = img::rasterize_tubes(40, 20, tubes, 0.1f);
    const auto at = [&](int x, int y) {
        return std::size_t(y) * 40 + x;
    };
    EXPECT_EQ(s.classes[at(5, 10)], img::PixelClass::Surface); // on the far tube's axis
    EXPECT_NEAR(s.depth[at(5, 10)], 10.0f - 5.0f * 0.1f, 0.01f);
    EXPECT_EQ(s.classes[at(5, 14)], img::PixelClass::Contour); // 4.5 px off the axis
    EXPECT_EQ(s.mask[at(5, 14)], 255);
    EXPECT_EQ(s.classes[at(5, 0)], img::PixelClass::Background);
    EXPECT_EQ(s.owner[at(20, 10)], 1); // the crossing shows the nearer tube
    EXPECT_LT(s.depth[at(20, 10)], 4.0f);
    EXPECT_THROW(img::rasterize_tubes(0, 5, tubes, 0.1f), ramus::engine::Error);
}
