// Golden images of every style on the built-in tree (geometry::make_demo_vessel_tree, U from
// geometry::compute_u at the root end, scalar = the local tube radius), rendered through the full
// frame (mask/depth -> contour -> JFA -> V -> composite) on lavapipe with validation.
// Tolerance (tests/golden/README.md): PSNR >= 40 dB over RGB and at most 0.1% of the pixels with
// a channel off by more than 5/255. Goldens: tests/golden/composite_<name>_320x240.png; write them
// with RAMUS_UPDATE_GOLDENS=1 (then inspect and commit). RAMUS_GALLERY_DIR=DIR additionally
// renders each style at RAMUS_GALLERY_SIZE (default 1920x1080) into DIR and prints the median of
// 5 frame times per style (record + submit + wait of the whole graph).
#include "engine/core/png_io.h"
#include "geometry/param/u_coordinate.h"
#include "geometry/shapes/tube_tree.h"
#include "tests/passes/composite_vk_test_frame.h"
#include "tools/app/assets/brick_texture.h"
#include "tools/app/frame_renderer.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <gtest/gtest.h>

namespace {

using ramus::passes::CompositeParams;
namespace p = ramus::passes;

struct GalleryEntry {
    std::string name;
    std::uint32_t styles;
    std::string figure; ///< the paper figure it reproduces
    void (*tweak)(CompositeParams&) = nullptr;
};

const std::vector<GalleryEntry>& gallery() {
    static const std::vector<GalleryEntry> g = {
        {"shaded", 0, "-"},
        {"uv", p::kStyleUv, "Fig. 7"},
        {"u", p::kStyleU, "Fig. 1"},
        {"v", p::kStyleV, "Fig. 5"},
        {"isolines", p::kStyleIsolines, "Figs. 1, 7"},
        {"hatching", p::kStyleHatching, "Fig. 11 (right)"},
        {"glow", p::kStyleGlow | p::kStyleIsolines, "Fig. 9",
         [](CompositeParams& c) {
             c.glow_line_spacing = 6.0f;
         }},
        {"contour", p::kStyleContour, "Fig. 16"},
        {"contour_dashed", p::kStyleContour, "Fig. 15",
         [](CompositeParams& c) {
             c.contour.dashed = true;
             c.contour.chroma_depth = false;
             c.contour.dash_follows_scalar = true;
         }},
        {"contour_arrows", p::kStyleContour, "Fig. 14 (top)",
         [](CompositeParams& c) {
             c.contour.arrows = true;
             c.contour.width = 14.0f;
             c.contour.chroma_depth = false;
             c.contour.colour = {0.1f, 0.1f, 0.45f};
         }},
        {"decals", p::kStyleDecals, "Fig. 14 (bottom)"},
        {"texture", p::kStyleTexture, "Fig. 23"},
        {"stipple", p::kStyleStipple, "Fig. 21"},
        {"scalar", p::kStyleScalar, "Fig. 17 (colour map only)"},
        {"hatching_scalar", p::kStyleHatching, "Fig. 12",
         [](CompositeParams& c) {
             c.hatching.scalar_drives_variation = true;
         }},
        {"fig10_glow_hatching", p::kStyleGlow | p::kStyleHatching, "Fig. 10",
         [](CompositeParams& c) {
             c.base_colour = {0.85f, 0.85f, 0.85f};
             c.glow_colour = {0.9f, 0.55f, 0.1f};
         }},
        {"fig17_scalar_chroma_hatching", p::kStyleScalar | p::kStyleContour | p::kStyleHatching,
         "Fig. 17",
         [](CompositeParams& c) {
             c.hatching.ink = 0.6f;
         }},
    };
    return g;
}

class StyleGallery : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        if (!ramus::engine::vulkan_device_available()) {
            return;
        }
        tree_ = new ramus::geometry::TubeTree(ramus::geometry::make_demo_vessel_tree());
        const auto& V = tree_->mesh.V;
        Eigen::Index root = 0;
        (V.rowwise() - tree_->root.position.transpose()).rowwise().squaredNorm().minCoeff(&root);
        const auto u = ramus::geometry::compute_u(tree_->mesh, int(root));
        tree_->mesh.vertex_fields["u"] = u.U;
        u_max_ = float(u.U.maxCoeff());
    }
    static void TearDownTestSuite() {
        delete tree_;
        tree_ = nullptr;
    }

    static ramus::test::CompositeScene scene() {
        ramus::test::CompositeScene s;
        s.vertices = ramus::app::mesh_vertices(tree_->mesh, "u");
        s.indices = ramus::app::mesh_indices(tree_->mesh);
        const auto& r = tree_->local_radius;
        for (Eigen::Index i = 0; i < r.size(); ++i) {
            s.scalar.push_back(float(r(i)));
        }
        return s;
    }

    /// The frame's automatic parameters (what `ramus render` fills for auto keys).
    static CompositeParams frame_params(const GalleryEntry& e, const ramus::engine::Bounds& b,
                                        const ramus::engine::CameraMatrices& cam) {
        CompositeParams c;
        c.styles = e.styles;
        c.u_max = u_max_;
        c.v_max = 1.0f;
        const float radius = b.radius();
        // Chroma-depth over the middle of the depth range the bounding sphere allows.
        c.contour.near_depth = std::max(cam.distance - 0.6f * radius, 1e-3f);
        c.contour.far_depth = cam.distance + 0.6f * radius;
        const auto& r = tree_->local_radius;
        c.scalar_min = float(r.minCoeff());
        c.scalar_max = float(r.maxCoeff());
        c.glow_radius = 30.0f;
        if (e.tweak) {
            e.tweak(c);
        }
        return c;
    }

    static ramus::geometry::TubeTree* tree_;
    static float u_max_;
};

ramus::geometry::TubeTree* StyleGallery::tree_ = nullptr;
float StyleGallery::u_max_ = 1.0f;

struct Rendered {
    ramus::test::CompositeResult result;
    double ms = 0.0;
};

Rendered render(ramus::test::CompositeRunner& runner, const ramus::test::CompositeScene& s,
                const CompositeParams& params, int w, int h,
                const ramus::engine::CameraMatrices& cam, float pixel_world) {
    ramus::test::CompositeView view;
    view.width = w;
    view.height = h;
    view.depth_ref = cam.distance;
    view.extrusion = 1.2f * pixel_world;
    Rendered r;
    r.result = runner.run(s, params, view, &cam);
    r.ms = runner.last_submit_ms();
    return r;
}

} // namespace

TEST_F(StyleGallery, GoldenImagePerStyle) {
    if (!tree_) {
        GTEST_SKIP() << "no Vulkan ICD present";
    }
    const int w = 320, h = 240;
    ramus::test::CompositeRunner runner;
    const auto brick = ramus::app::make_brick_texture();
    runner.kernels().set_texture(brick.width, brick.height, brick.pixels);
    const auto s = scene();
    const ramus::engine::GpuMesh probe(runner.context(), s.vertices, s.indices);
    const auto options = ramus::app::demo_frame_options(w, h);
    const auto cam = ramus::engine::orbit_camera(options.camera, probe.bounds(), float(w) / h);
    const float pixel_world = 2.0f * cam.tan_half_fov_y * cam.distance / float(h);
    const bool update = std::getenv("RAMUS_UPDATE_GOLDENS") != nullptr;
    const std::filesystem::path dir = std::filesystem::path(RAMUS_SOURCE_DIR) / "tests/golden";
    for (const GalleryEntry& e : gallery()) {
        SCOPED_TRACE(e.name);
        const CompositeParams params = frame_params(e, probe.bounds(), cam);
        const auto a = render(runner, s, params, w, h, cam, pixel_world);
        const auto b = render(runner, s, params, w, h, cam, pixel_world);
        // The contour quads are appended by atomics in any order and overlapping quads' depth
        // then depends on the draw order, so two renders may differ in a few contour pixels.
        std::size_t differing = 0;
        for (std::size_t i = 0; i < a.result.rgba.size(); i += 4) {
            differing += std::memcmp(&a.result.rgba[i], &b.result.rgba[i], 4) != 0;
        }
        std::printf("[ repeat %s ] %zu pixels differ between two renders\n", e.name.c_str(),
                    differing);
        EXPECT_LE(differing, std::size_t(w) * h / 1000) << "not reproducible";
        const auto path = dir / ("composite_" + e.name + "_320x240.png");
        if (update) {
            ramus::engine::write_png(path, w, h, 4, a.result.rgba);
            continue;
        }
        if (!std::filesystem::exists(path)) {
            ADD_FAILURE() << "missing golden " << path << " (RAMUS_UPDATE_GOLDENS=1 writes it)";
            continue;
        }
        const auto golden = ramus::engine::read_png_rgba(path);
        ASSERT_EQ(golden.width, std::uint32_t(w));
        ASSERT_EQ(golden.height, std::uint32_t(h));
        double se = 0.0;
        std::size_t failing = 0;
        for (std::size_t i = 0; i < golden.pixels.size(); i += 4) {
            bool bad = false;
            for (int c = 0; c < 3; ++c) {
                const int d = int(golden.pixels[i + c]) - int(a.result.rgba[i + c]);
                se += double(d) * d;
                bad = bad || std::abs(d) > 5;
            }
            failing += bad;
        }
        const double mse = se / (3.0 * w * h);
        const double psnr = mse == 0.0 ? 999.0 : 10.0 * std::log10(255.0 * 255.0 / mse);
        const double fraction = double(failing) / (double(w) * h);
        std::printf("[ golden %s ] PSNR %.1f dB, %.4f%% pixels off by > 5/255\n", e.name.c_str(),
                    psnr, 100.0 * fraction);
        EXPECT_GE(psnr, 40.0);
        EXPECT_LE(fraction, 0.001);
    }
    EXPECT_EQ(runner.validation_messages(), 0u);
}

TEST_F(StyleGallery, GalleryAndTimings) {
    const char* out = std::getenv("RAMUS_GALLERY_DIR");
    if (!tree_ || !out) {
        GTEST_SKIP() << "set RAMUS_GALLERY_DIR to render the gallery";
    }
    int w = 1920, h = 1080;
    if (const char* size = std::getenv("RAMUS_GALLERY_SIZE")) {
        ASSERT_EQ(std::sscanf(size, "%dx%d", &w, &h), 2);
    }
    ramus::test::CompositeRunner runner;
    const auto brick = ramus::app::make_brick_texture();
    runner.kernels().set_texture(brick.width, brick.height, brick.pixels);
    const auto s = scene();
    const ramus::engine::GpuMesh probe(runner.context(), s.vertices, s.indices);
    const auto options = ramus::app::demo_frame_options(w, h);
    const auto cam = ramus::engine::orbit_camera(options.camera, probe.bounds(), float(w) / h);
    const float pixel_world = 2.0f * cam.tan_half_fov_y * cam.distance / float(h);
    std::filesystem::create_directories(out);
    for (const GalleryEntry& e : gallery()) {
        CompositeParams params = frame_params(e, probe.bounds(), cam);
        params.glow_radius *= float(h) / 240.0f; // the same look at any size
        if (!params.contour.world_width) {
            params.contour.width *= std::max(1.0f, float(h) / 480.0f);
        }
        params.line_width *= std::max(1.0f, float(h) / 480.0f);
        std::vector<double> ms;
        Rendered last;
        render(runner, s, params, w, h, cam, pixel_world); // warm-up (pipeline compilation)
        for (int i = 0; i < 5; ++i) {
            last = render(runner, s, params, w, h, cam, pixel_world);
            ms.push_back(last.ms);
        }
        std::sort(ms.begin(), ms.end());
        const auto path = std::filesystem::path(out) / (e.name + ".png");
        ramus::engine::write_png(path, w, h, 4, last.result.rgba);
        std::printf("[ gallery ] %-30s %s  %dx%d frame median of 5: %.1f ms (min %.1f)  %s\n",
                    e.name.c_str(), path.string().c_str(), w, h, ms[2], ms[0], e.figure.c_str());
    }
    EXPECT_EQ(runner.validation_messages(), 0u);
}
