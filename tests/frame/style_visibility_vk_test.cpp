// The default styles must show on real vessel meshes, not only on the built-in demo tree: every
// *.ply of ../shared/data/meshes, parameterized as `ramus param` does it (cleaned, largest
// component, detected root), rendered at 1024x768 with the default camera through
// FrameRenderer::render_styled (automatic keys from the mesh and the camera) on lavapipe with
// validation. Changes are mean |a - b| over the surface pixels (those of the shaded frame) and
// R, G, B, in /255:
//   - default hatching against the plain shaded surface: >= 20; on the frame's thickest and
//     thinnest vessels (widest and narrowest tenth of the surface by on-screen width) >= 10 with
//     at least 5% stroke cores;
//   - every pair of gallery styles (demo_gallery) on three meshes: >= 10 (a pair that differs
//     only by the glow, which draws off the surface, over the background pixels it colours).
// Each mesh is parameterized once per process (a few seconds for the largest).
#include "tests/engine/vk_test_fixture.h"
#include "tests/support/shared_data.h"

#include "geometry/io/read_mesh.h"
#include "geometry/mesh/clean.h"
#include "geometry/mesh/mesh_scale.h"
#include "geometry/param/parameterize.h"
#include "passes/frame/frame_renderer.h"
#include "passes/frame/scene_mesh.h"
#include "passes/frame/style_presets.h"
#include "passes/frame/style_settings.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <gtest/gtest.h>
#include <map>
#include <string>
#include <vector>

namespace {

using namespace ramus;

constexpr std::uint32_t kWidth = 1024, kHeight = 768;
constexpr double kMinHatchingChange = 20.0;
constexpr double kMinGalleryPairChange = 10.0;
// Strokes visible on the thickest and the thinnest vessels: their mean change at least half the
// overall bar, and this share of their pixels stroke cores (>= 30% darker than shaded).
constexpr double kMinVesselChange = 10.0;
constexpr double kMinStrokeFraction = 0.05;
// The gallery pairs on a thick-trunked, a thin-branched and a sparse coronary mesh.
const char* const kGalleryMeshes[] = {"aorta_bifurcation_closed", "cerebral_tree_open",
                                      "coronary_tree_closed"};

std::vector<std::filesystem::path> real_meshes() {
    std::vector<std::filesystem::path> out;
    const auto dir = test::shared_dir() / "data" / "meshes";
    if (!std::filesystem::is_directory(dir)) {
        return out;
    }
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() == ".ply") {
            out.push_back(entry.path());
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

/// A real mesh as `ramus param` writes it: U and the geodesic field (the scalar that `ramus
/// render PARAM.ply --style scalar` picks).
struct RealScene {
    geometry::Mesh mesh;
    std::vector<float> scalar;
    double vessel_radius = 0.0;
};

const RealScene& real_scene(const std::filesystem::path& path) {
    static std::map<std::filesystem::path, RealScene> cache;
    auto it = cache.find(path);
    if (it == cache.end()) {
        RealScene s;
        s.mesh = geometry::read_mesh(path);
        geometry::clean_mesh(s.mesh);
        geometry::ParameterizeOptions options;
        options.features = false;
        const geometry::Parameterization p = geometry::parameterize(s.mesh, options);
        s.mesh.vertex_fields["u"] = p.U;
        s.mesh.vertex_fields["geodesic"] = p.G;
        s.scalar = frame::resolve_vertex_scalar(s.mesh, "");
        s.vessel_radius = geometry::measure_mesh(s.mesh.V, s.mesh.F).radius;
        it = cache.emplace(path, std::move(s)).first;
    }
    return it->second;
}

frame::FrameOptions options_for(const RealScene& scene) {
    frame::FrameOptions options; // default camera, Y up as `ramus render`
    options.width = kWidth;
    options.height = kHeight;
    options.vessel_radius = scene.vessel_radius;
    return options;
}

/// Surface pixels: those the shaded frame does not leave at the white background.
std::vector<bool> surface_mask(const std::vector<std::uint8_t>& shaded) {
    std::vector<bool> m(shaded.size() / 4);
    for (std::size_t i = 0; i < m.size(); ++i) {
        m[i] = shaded[4 * i] != 255 || shaded[4 * i + 1] != 255 || shaded[4 * i + 2] != 255;
    }
    return m;
}

struct Change {
    double mean = 0.0;    ///< mean |a - b| over the pixels and R, G, B, in /255
    double strokes = 0.0; ///< fraction of the pixels where b is >= 30% darker than a
};

Change change(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b,
              const std::vector<bool>& mask) {
    double sum = 0.0;
    std::size_t n = 0, dark = 0;
    for (std::size_t i = 0; i < mask.size(); ++i) {
        if (mask[i]) {
            int sa = 0, sb = 0;
            for (int c = 0; c < 3; ++c) {
                sum += std::abs(int(a[4 * i + c]) - int(b[4 * i + c]));
                sa += a[4 * i + c];
                sb += b[4 * i + c];
            }
            dark += 100 * sb <= 70 * sa;
            ++n;
        }
    }
    return n == 0 ? Change{} : Change{sum / (3.0 * double(n)), double(dark) / double(n)};
}

/// Background pixels that either image colours (not the white background).
std::vector<bool> drawn_background(const std::vector<std::uint8_t>& a,
                                   const std::vector<std::uint8_t>& b,
                                   const std::vector<bool>& surface) {
    std::vector<bool> m(surface.size());
    const auto white = [](const std::vector<std::uint8_t>& x, std::size_t i) {
        return x[4 * i] == 255 && x[4 * i + 1] == 255 && x[4 * i + 2] == 255;
    };
    for (std::size_t i = 0; i < m.size(); ++i) {
        m[i] = !surface[i] && (!white(a, i) || !white(b, i));
    }
    return m;
}

/// On-screen vessel width (pixels) through each surface pixel: the shortest of the surface runs
/// through it along the rows, the columns and the two diagonals (x sqrt 2); 0 off the surface.
std::vector<float> screen_width(const std::vector<bool>& surface) {
    const int w = int(kWidth), h = int(kHeight);
    std::vector<float> width(surface.size(), 0.0f);
    for (std::size_t i = 0; i < surface.size(); ++i) {
        width[i] = surface[i] ? 1e9f : 0.0f;
    }
    const int dirs[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
    for (const auto& d : dirs) {
        const float step = (d[0] != 0 && d[1] != 0) ? std::sqrt(2.0f) : 1.0f;
        std::vector<bool> done(surface.size(), false);
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                const std::size_t i = std::size_t(y) * w + x;
                // Start runs at their first pixel only.
                const int px = x - d[0], py = y - d[1];
                const bool prev =
                    px >= 0 && px < w && py >= 0 && py < h && surface[std::size_t(py) * w + px];
                if (!surface[i] || prev || done[i]) {
                    continue;
                }
                int n = 0;
                for (int qx = x, qy = y;
                     qx >= 0 && qx < w && qy >= 0 && qy < h && surface[std::size_t(qy) * w + qx];
                     qx += d[0], qy += d[1]) {
                    ++n;
                }
                for (int k = 0; k < n; ++k) {
                    const std::size_t j = std::size_t(y + k * d[1]) * w + (x + k * d[0]);
                    done[j] = true;
                    width[j] = std::min(width[j], float(n) * step);
                }
            }
        }
    }
    return width;
}

class StyleVisibility : public test::VulkanTest {};

} // namespace

TEST_F(StyleVisibility, DefaultHatchingShowsOnEveryRealMesh) {
    const auto meshes = real_meshes();
    if (meshes.empty()) {
        GTEST_SKIP() << "shared data not present: " << test::shared_dir() / "data" / "meshes";
    }
    frame::FrameRenderer renderer(context());
    const frame::StyleSettings shaded = frame::make_style_settings({}, {{"style", "shaded"}});
    const frame::StyleSettings hatching = frame::make_style_settings({}, {{"style", "hatching"}});
    for (const auto& path : meshes) {
        const std::string name = path.stem().string();
        SCOPED_TRACE(name);
        const RealScene& scene = real_scene(path);
        const engine::GpuMesh gpu = frame::upload_mesh(context(), scene.mesh, "u");
        const frame::FrameOptions options = options_for(scene);
        const auto a = renderer.render_styled(gpu, scene.scalar, options, shaded);
        const auto b = renderer.render_styled(gpu, scene.scalar, options, hatching);
        const std::vector<bool> surface = surface_mask(a.rgba);
        const std::vector<float> width = screen_width(surface);
        std::vector<float> widths;
        for (std::size_t i = 0; i < surface.size(); ++i) {
            if (surface[i]) {
                widths.push_back(width[i]);
            }
        }
        ASSERT_GT(widths.size(), std::size_t(kWidth) * kHeight / 100) << "mesh not in view";
        std::sort(widths.begin(), widths.end());
        // Thickest: the widest tenth of the surface; thinnest: the narrowest tenth.
        const float thick_from = widths[widths.size() * 9 / 10];
        const float thin_to = widths[widths.size() / 10];
        std::vector<bool> thick(surface.size()), thin(surface.size());
        for (std::size_t i = 0; i < surface.size(); ++i) {
            thick[i] = surface[i] && width[i] >= thick_from;
            thin[i] = surface[i] && width[i] <= thin_to;
        }
        const Change all = change(a.rgba, b.rgba, surface);
        const Change on_thick = change(a.rgba, b.rgba, thick);
        const Change on_thin = change(a.rgba, b.rgba, thin);
        const double pixel_world =
            2.0 * a.camera.tan_half_fov_y * a.camera.center_depth / double(kHeight);
        std::printf("[ hatching %-25s ] r̄ %.3g = %.1f px; mean |hatching - shaded| %.1f/255, "
                    "%.0f%% stroke px; thickest tenth (>= %.0f px wide) %.1f, %.0f%%; thinnest "
                    "tenth (<= %.0f px) %.1f, %.0f%%\n",
                    name.c_str(), scene.vessel_radius, scene.vessel_radius / pixel_world, all.mean,
                    100.0 * all.strokes, thick_from, on_thick.mean, 100.0 * on_thick.strokes,
                    thin_to, on_thin.mean, 100.0 * on_thin.strokes);
        EXPECT_GE(all.mean, kMinHatchingChange);
        EXPECT_GE(on_thick.mean, kMinVesselChange) << "thickest vessel";
        EXPECT_GE(on_thin.mean, kMinVesselChange) << "thinnest vessel";
        EXPECT_GE(on_thick.strokes, kMinStrokeFraction) << "no strokes on the thickest vessel";
        EXPECT_GE(on_thin.strokes, kMinStrokeFraction) << "no strokes on the thinnest vessel";
    }
}

TEST_F(StyleVisibility, GalleryStylesDifferOnRealMeshes) {
    const auto& gallery = frame::demo_gallery();
    frame::FrameRenderer renderer(context());
    const frame::StyleSettings shaded = frame::make_style_settings({}, {{"style", "shaded"}});
    for (const char* name : kGalleryMeshes) {
        SCOPED_TRACE(name);
        const auto path = test::shared_mesh(std::string(name) + ".ply");
        RAMUS_REQUIRE_SHARED_FILE(path);
        const RealScene& scene = real_scene(path);
        const engine::GpuMesh gpu = frame::upload_mesh(context(), scene.mesh, "u");
        const frame::FrameOptions options = options_for(scene);
        const std::vector<bool> surface =
            surface_mask(renderer.render_styled(gpu, scene.scalar, options, shaded).rgba);
        std::vector<std::vector<std::uint8_t>> images;
        std::vector<std::uint32_t> styles;
        for (const frame::StylePreset& preset : gallery) {
            const frame::StyleSettings style = frame::preset_style_options(preset, kHeight);
            images.push_back(renderer.render_styled(gpu, scene.scalar, options, style).rgba);
            styles.push_back(style.params.styles);
        }
        double least = 1e9;
        std::string least_pair;
        for (std::size_t i = 0; i < images.size(); ++i) {
            for (std::size_t j = i + 1; j < images.size(); ++j) {
                // The glow draws only off the surface ("glow" is "isolines" plus the glow): such
                // a pair is compared over the background pixels either of them colours.
                const bool glow_only = (styles[i] ^ styles[j]) == passes::kStyleGlow;
                const double d =
                    change(images[i], images[j],
                           glow_only ? drawn_background(images[i], images[j], surface) : surface)
                        .mean;
                const std::string pair =
                    gallery[i].name + " / " + gallery[j].name + (glow_only ? " (background)" : "");
                EXPECT_GE(d, kMinGalleryPairChange) << pair;
                if (d < least) {
                    least = d;
                    least_pair = pair;
                }
            }
        }
        std::printf("[ gallery %-25s ] least pairwise change %.1f/255 (%s)\n", name, least,
                    least_pair.c_str());
    }
}
