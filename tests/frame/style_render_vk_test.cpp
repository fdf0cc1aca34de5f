// FrameRenderer::render_styled (ramus render --style ... --dump DIR) on lavapipe with validation:
// the dump files of DESIGN.md exist with the documented encodings and agree with each other.
#include "engine/core/png_io.h"
#include "engine/image/pfm.h"
#include "geometry/shapes/primitives.h"
#include "passes/frame/demo_scene.h"
#include "passes/frame/frame_renderer.h"
#include "passes/frame/scene_mesh.h"
#include "tests/engine/vk_test_fixture.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

class StyleRenderVk : public ramus::test::VulkanTest {};

TEST_F(StyleRenderVk, DumpFilesAreConsistent) {
    ramus::geometry::Mesh mesh = ramus::geometry::make_cylinder(1.0, 8.0, 48, 16, true);
    Eigen::VectorXd u = mesh.V.col(2).array() + 4.0;
    mesh.vertex_fields["u"] = u;
    const auto dir = std::filesystem::temp_directory_path() / "ramus_style_dump_test";
    std::filesystem::remove_all(dir);
    {
        const auto gpu = ramus::frame::upload_mesh(context(), mesh, "u");
        ramus::frame::FrameRenderer renderer(context());
        ramus::frame::StyleSettings style;
        ramus::frame::set_style_parameter(style, "style", "hatching,contour,glow");
        const auto scalar = ramus::frame::resolve_vertex_scalar(mesh, "");
        const auto frame =
            renderer.render_styled(gpu, scalar, ramus::frame::FrameOptions{}, style, dir);
        ASSERT_EQ(frame.rgba.size(), std::size_t(frame.width) * frame.height * 4);
    }
    const auto mask = ramus::engine::read_png_rgba(dir / "mask.png");
    const auto depth = ramus::engine::image::read_pfm(dir / "depth.pfm");
    const auto seed = ramus::engine::image::read_pfm(dir / "seed.pfm");
    const auto v = ramus::engine::image::read_pfm(dir / "v.pfm");
    const auto uu = ramus::engine::image::read_pfm(dir / "u.pfm");
    const std::size_t n = std::size_t(depth.width) * depth.height;
    ASSERT_EQ(mask.pixels.size(), 4 * n);
    ASSERT_EQ(seed.pixels.size(), n);
    std::size_t surface = 0, contour = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const int m = mask.pixels[4 * i];
        ASSERT_TRUE(m == 0 || m == 128 || m == 255) << m;
        if (m == 255) {
            ++contour;
            EXPECT_EQ(seed.pixels[i], 0.0f);
            EXPECT_EQ(v.pixels[i], 0.0f);
        } else if (m == 128) {
            ++surface;
            EXPECT_GT(depth.pixels[i], 0.0f);
            EXPECT_GE(uu.pixels[i], float(u.minCoeff()) - 1e-3f);
            EXPECT_LE(uu.pixels[i], float(u.maxCoeff()) + 1e-3f);
            if (std::isfinite(v.pixels[i])) {
                EXPECT_GT(seed.pixels[i], 0.0f);
            }
        }
    }
    EXPECT_GT(surface, 1000u);
    EXPECT_GT(contour, 100u);
    // position.pfm: world positions on the cylinder (radius 1 about z, |z| <= 4 from the centre
    // of an 8 long tube) where the surface is, NaN on the background.
    const auto position = ramus::engine::image::read_pfm(dir / "position.pfm");
    ASSERT_EQ(position.channels, 3);
    ASSERT_EQ(position.pixels.size(), 3 * n);
    double worst = 0.0;
    std::size_t checked = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const float x = position.pixels[3 * i], y = position.pixels[3 * i + 1],
                    z = position.pixels[3 * i + 2];
        if (mask.pixels[4 * i] == 0) {
            EXPECT_TRUE(std::isnan(x)) << i;
            continue;
        }
        if (mask.pixels[4 * i] == 128 && z > mesh.V.col(2).minCoeff() + 0.1 &&
            z < mesh.V.col(2).maxCoeff() - 0.1) {
            worst = std::max(worst, std::abs(std::hypot(double(x), double(y)) - 1.0));
            ++checked;
        }
    }
    EXPECT_GT(checked, 500u);
    EXPECT_LT(worst, 0.02); // the 48-gon's chord sag is 0.2%; depth interpolation a bit more
    // Plain PFM: three header lines, no comments.
    std::ifstream raw(dir / "depth.pfm", std::ios::binary);
    std::string l1, l2, l3;
    std::getline(raw, l1);
    std::getline(raw, l2);
    std::getline(raw, l3);
    EXPECT_EQ(l1, "Pf");
    EXPECT_EQ(l2, std::to_string(depth.width) + " " + std::to_string(depth.height));
    EXPECT_EQ(l3, "-1.0");
    // dump.json: the files, the camera and the style.
    std::ifstream js(dir / "dump.json");
    const nlohmann::json j = nlohmann::json::parse(js);
    for (const char* f : {"mask.png", "depth.pfm", "contour_depth.pfm", "seed.pfm", "v.pfm",
                          "u.pfm", "position.pfm"}) {
        EXPECT_TRUE(j["files"].contains(f)) << f;
        EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
    }
    EXPECT_EQ(j["camera"]["view"].size(), 4u);
    EXPECT_EQ(j["camera"]["viewport"][2].get<int>(), depth.width);
    EXPECT_EQ(j["mesh"]["vertices"].get<long>(), mesh.V.rows());
    EXPECT_EQ(j["style"]["styles"].get<std::string>(), "hatching,glow,contour");
    std::filesystem::remove_all(dir);
}

// The `branches` style: one colour per branch id, rastered flat. A tube whose lower half is
// branch 0 and upper half branch 5: every pixel below the cut has one chromaticity, every pixel
// above another, and no pixel shows the ids in between (an interpolated scalar would paint bands
// of ids 1-4 across the triangles that straddle the cut).
TEST_F(StyleRenderVk, BranchesColourEachBranchFlat) {
    ramus::geometry::Mesh mesh = ramus::geometry::make_cylinder(1.0, 8.0, 48, 16, true);
    const double z_mid = 0.5 * (mesh.V.col(2).minCoeff() + mesh.V.col(2).maxCoeff());
    Eigen::VectorXd branch(mesh.V.rows());
    for (Eigen::Index v = 0; v < branch.size(); ++v) {
        branch[v] = mesh.V(v, 2) < z_mid ? 0.0 : 5.0;
    }
    mesh.vertex_fields["branch"] = branch;
    mesh.vertex_fields["u"] = mesh.V.col(2);
    const auto dir = std::filesystem::temp_directory_path() / "ramus_style_branches_test";
    std::filesystem::remove_all(dir);
    ramus::frame::StyleSettings style;
    ramus::frame::set_style_parameter(style, "style", "branches");
    ramus::frame::set_style_parameter(style, "shading", "none"); // the albedo itself
    EXPECT_EQ(ramus::frame::style_scalar_spec(style), "branch");
    ramus::frame::RenderedFrame frame;
    {
        const auto gpu = ramus::frame::upload_mesh(context(), mesh, "u");
        ramus::frame::FrameRenderer renderer(context());
        const auto scalar =
            ramus::frame::resolve_vertex_scalar(mesh, ramus::frame::style_scalar_spec(style));
        frame = renderer.render_styled(gpu, scalar, ramus::frame::FrameOptions{}, style, dir);
    }
    const auto position = ramus::engine::image::read_pfm(dir / "position.pfm");
    const auto mask = ramus::engine::read_png_rgba(dir / "mask.png");
    ASSERT_EQ(position.width, frame.width);
    auto chroma = [&](std::size_t i) {
        const double r = frame.rgba[4 * i], g = frame.rgba[4 * i + 1], b = frame.rgba[4 * i + 2];
        const double s = std::max(r + g + b, 1.0);
        return Eigen::Vector2d(r / s, g / s);
    };
    std::vector<Eigen::Vector2d> low, high;
    std::vector<std::size_t> near_cut;
    for (std::size_t y = 0; y < frame.height; ++y) {
        for (std::size_t x = 0; x < frame.width; ++x) {
            const std::size_t i = y * frame.width + x;
            const std::size_t d = i; // read_pfm and the frame: top row first
            if (mask.pixels[4 * d] != 128) {
                continue;
            }
            const double z = position.pixels[3 * d + 2];
            if (z < z_mid - 0.7) {
                low.push_back(chroma(i));
            } else if (z > z_mid + 0.7) {
                high.push_back(chroma(i));
            } else {
                near_cut.push_back(i);
            }
        }
    }
    ASSERT_GT(low.size(), 500u);
    ASSERT_GT(high.size(), 500u);
    auto mean = [](const std::vector<Eigen::Vector2d>& v) {
        Eigen::Vector2d m = Eigen::Vector2d::Zero();
        for (const auto& c : v) {
            m += c;
        }
        return Eigen::Vector2d(m / static_cast<double>(v.size()));
    };
    const Eigen::Vector2d a = mean(low), b = mean(high);
    EXPECT_GT((a - b).norm(), 0.05); // two distinct colours
    for (const auto& c : low) {
        ASSERT_LT((c - a).norm(), 0.02);
    }
    for (const auto& c : high) {
        ASSERT_LT((c - b).norm(), 0.02);
    }
    // Across the cut every pixel is one of the two colours, none in between.
    for (const std::size_t i : near_cut) {
        const Eigen::Vector2d c = chroma(i);
        EXPECT_LT(std::min((c - a).norm(), (c - b).norm()), 0.02) << i;
    }
}
