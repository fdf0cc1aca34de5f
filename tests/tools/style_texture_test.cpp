// The project's brick texture: deterministic, tileable running bond with mortar joints of the
// requested width.
#include "assets/brick_texture.h"
#include "assets/embedded.h"
#include "engine/core/error.h"
#include "engine/core/png_io.h"

#include <cstdlib>
#include <gtest/gtest.h>
#include <stdexcept>
#include <string>

namespace {

bool is_mortar(const ramus::engine::Rgba8Image& img, std::uint32_t x, std::uint32_t y) {
    const std::uint8_t* p = &img.pixels[(std::size_t(y) * img.width + x) * 4];
    return p[1] > 150; // mortar is light grey, brick green channel stays below ~0.35
}

} // namespace

TEST(StyleTexture, BrickLayoutAndMortarWidth) {
    ramus::assets::BrickTextureSpec spec;
    const auto img = ramus::assets::make_brick_texture(spec);
    ASSERT_EQ(img.width, spec.width);
    ASSERT_EQ(img.height, spec.height);
    ASSERT_EQ(img.pixels.size(), std::size_t(spec.width) * spec.height * 4);
    // A vertical cut through the middle of a brick of course 0: mortar rows = one joint per
    // course boundary, spec.mortar pixels in total per course (half at each edge).
    const std::uint32_t x = spec.width / 4;
    std::uint32_t mortar_rows = 0;
    for (std::uint32_t y = 0; y < spec.height / 2; ++y) {
        mortar_rows += is_mortar(img, x, y);
    }
    EXPECT_EQ(mortar_rows, spec.mortar);
    // Course 0 has a vertical joint at x = 0 and width / 2, course 1 offset by a quarter width.
    const std::uint32_t y0 = spec.height / 4, y1 = 3 * spec.height / 4;
    EXPECT_TRUE(is_mortar(img, spec.width / 2, y0));
    EXPECT_FALSE(is_mortar(img, spec.width / 4, y0));
    EXPECT_TRUE(is_mortar(img, spec.width / 4, y1));
    EXPECT_FALSE(is_mortar(img, spec.width / 2, y1));
    // Opaque everywhere.
    for (std::size_t i = 3; i < img.pixels.size(); i += 4) {
        ASSERT_EQ(img.pixels[i], 255);
    }
}

TEST(StyleTexture, DeterministicAndTileable) {
    const auto a = ramus::assets::make_brick_texture();
    const auto b = ramus::assets::make_brick_texture();
    EXPECT_EQ(a.pixels, b.pixels);
    // Tileable: the joint pattern wraps (column 0 and the last column both lie in the joint).
    for (std::uint32_t y = 0; y < a.height; ++y) {
        EXPECT_EQ(is_mortar(a, 0, y), is_mortar(a, a.width - 1, y)) << y;
    }
    for (std::uint32_t x = 0; x < a.width; ++x) {
        EXPECT_EQ(is_mortar(a, x, 0), is_mortar(a, x, a.height - 1)) << x;
    }
    ramus::assets::BrickTextureSpec other;
    other.seed = 8;
    EXPECT_NE(ramus::assets::make_brick_texture(other).pixels, a.pixels);
}

TEST(StyleTexture, RejectsBadSizes) {
    ramus::assets::BrickTextureSpec s;
    s.width = 4;
    EXPECT_THROW(ramus::assets::make_brick_texture(s), std::invalid_argument);
    s = {};
    s.mortar = 40;
    EXPECT_THROW(ramus::assets::make_brick_texture(s), std::invalid_argument);
    s = {};
    s.height = 100000;
    EXPECT_THROW(ramus::assets::make_brick_texture(s), std::invalid_argument);
}

// The embedded textures/brick.png is exactly the generator's default texture (PNG is lossless).
// RAMUS_UPDATE_ASSETS=1 writes it anew into assets/.
TEST(StyleTexture, EmbeddedBrickPngIsTheGeneratorsTexture) {
    const auto generated = ramus::assets::make_brick_texture();
    if (std::getenv("RAMUS_UPDATE_ASSETS") != nullptr) {
        ramus::engine::write_png(std::string(RAMUS_SOURCE_DIR) + "/assets/textures/brick.png",
                                 generated.width, generated.height, 4, generated.pixels);
        GTEST_SKIP() << "wrote assets/textures/brick.png";
    }
    const auto bytes = ramus::assets::embedded_file("textures/brick.png");
    ASSERT_FALSE(bytes.empty());
    const auto embedded = ramus::engine::decode_png_rgba(bytes, "textures/brick.png");
    EXPECT_EQ(embedded.width, generated.width);
    EXPECT_EQ(embedded.height, generated.height);
    EXPECT_EQ(embedded.pixels, generated.pixels);
    EXPECT_TRUE(ramus::assets::embedded_file("textures/none.png").empty());
    const std::uint8_t junk[] = {1, 2, 3};
    EXPECT_THROW(ramus::engine::decode_png_rgba(junk, "junk"), ramus::engine::Error);
}
