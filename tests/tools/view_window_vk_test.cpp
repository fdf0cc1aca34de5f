// `ramus view` end to end: the real binary in a window under Xvfb (xvfb-run -a) on lavapipe with
// validation. A script resizes the window and orbits the camera; the saved screenshot (read back
// from the swapchain image) must be non-blank, have the resized size, and match a headless
// FrameRenderer render of the same view (the same code path as `ramus render`) with the golden
// criteria: PSNR >= 40 dB over RGB and at most 0.1% of pixels with a channel off by more than
// 5/255. Skipped with a message when there is neither a DISPLAY nor xvfb-run.
#include "tests/engine/vk_test_fixture.h"
#include "tests/support/shared_data.h"

#include "engine/core/png_io.h"
#include "geometry/io/read_mesh.h"
#include "geometry/io/write_mesh.h"
#include "geometry/shapes/tube_tree.h"
#include "passes/frame/demo_scene.h"
#include "passes/frame/frame_renderer.h"
#include "passes/frame/scene_mesh.h"
#include "passes/frame/style_settings.h"
#include "tools/app/style_flags.h"
#include "tools/app/viewer/camera_control.h"
#include "tools/app/viewer/input_script.h"
#include "tools/app/viewer/viewer_app.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct ViewRun {
    int exit_code = -1;
    std::string out, err;
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// The launcher prefix, or empty when no display can be had.
std::string display_prefix() {
    if (std::system("command -v xvfb-run > /dev/null 2>&1") == 0) {
        return "xvfb-run -a -s '-screen 0 2048x1536x24' ";
    }
    const char* display = std::getenv("DISPLAY");
    return display && *display ? " " : "";
}

ViewRun run_view(const fs::path& dir, const std::string& args) {
    const fs::path ramus = ramus::test::binary_dir() / "ramus";
    const std::string cmd = display_prefix() + "'" + ramus.string() + "' view " + args + " > '" +
                            (dir / "out.txt").string() + "' 2> '" + (dir / "err.txt").string() +
                            "'";
    ViewRun r;
    const int status = std::system(cmd.c_str());
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(dir / "out.txt");
    r.err = slurp(dir / "err.txt");
    return r;
}

fs::path fresh_dir(const std::string& name) {
    const fs::path dir = ramus::test::binary_dir() / "view-tests" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

#define REQUIRE_VIEWER_ENV()                                                                       \
    do {                                                                                           \
        if (display_prefix().empty()) {                                                            \
            GTEST_SKIP() << "no DISPLAY and no xvfb-run: windowed tests skipped";                  \
        }                                                                                          \
        if (!fs::exists(ramus::test::binary_dir() / "ramus")) {                                    \
            GTEST_SKIP() << "the ramus binary is not built";                                       \
        }                                                                                          \
    } while (0)

class ViewWindow : public ramus::test::VulkanTest {};

} // namespace

TEST_F(ViewWindow, ResizeAndScriptedOrbitMatchHeadlessRender) {
    REQUIRE_VIEWER_ENV();
    using namespace ramus;
    const fs::path dir = fresh_dir("resize_orbit");
    {
        std::ofstream script(dir / "script.txt");
        script << "# resize, then orbit by dragging and a key\n"
                  "2 resize 400 300\n"
                  "4 drag 40 0\n"  // +10 degrees azimuth
                  "5 drag 0 -20\n" // -5 degrees elevation
                  "6 key right\n"  // +5 degrees azimuth
                  "7 key v\n";     // vsync off: the swapchain is re-created (MAILBOX/IMMEDIATE)
    }
    const fs::path shot = dir / "shot.png";
    const ViewRun r =
        run_view(dir, "--size 320x240 --frames 10 --orbit 30 --param off --validate "
                      "--script '" +
                          (dir / "script.txt").string() + "' --screenshot '" + shot.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err.find("VUID"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("alidation"), std::string::npos) << r.err;
    // 30 (default) + 10 + 5 + 30 (orbit) = 75; 20 - 5 = 15.
    double az = 0, el = 0;
    unsigned w = 0, h = 0, frames = 0;
    ASSERT_EQ(std::sscanf(r.out.c_str(), "camera %lf,%lf size %ux%u frames %u", &az, &el, &w, &h,
                          &frames),
              5)
        << r.out;
    EXPECT_NEAR(az, 75.0, 1e-3);
    EXPECT_NEAR(el, 15.0, 1e-3);
    EXPECT_EQ(w, 400u);
    EXPECT_EQ(h, 300u);
    EXPECT_EQ(frames, 10u);

    ASSERT_TRUE(fs::exists(shot));
    const engine::Rgba8Image image = engine::read_png_rgba(shot);
    ASSERT_EQ(image.width, 400u);
    ASSERT_EQ(image.height, 300u);

    ramus::frame::FrameOptions options = ramus::frame::demo_frame_options(400, 300);
    options.camera.azimuth_deg = 75.0f;
    options.camera.elevation_deg = 15.0f;
    ramus::frame::RenderedFrame ref;
    {
        const geometry::TubeTree tree = geometry::make_demo_vessel_tree();
        const engine::GpuMesh mesh = ramus::frame::upload_mesh(context(), tree.mesh);
        ramus::frame::FrameRenderer renderer(context());
        ref = renderer.render(mesh, options);
    }
    std::size_t covered = 0, failing = 0;
    double squared = 0.0;
    const std::size_t pixels = std::size_t{400} * 300;
    for (std::size_t p = 0; p < pixels; ++p) {
        int worst = 0;
        bool background = true;
        for (int c = 0; c < 3; ++c) {
            const int d = int(image.pixels[4 * p + c]) - int(ref.rgba[4 * p + c]);
            squared += double(d) * d;
            worst = std::max(worst, std::abs(d));
            background = background && image.pixels[4 * p + c] == 255;
        }
        failing += worst > 5;
        covered += !background;
    }
    const double mse = squared / (3.0 * pixels);
    const double psnr = mse == 0.0 ? INFINITY : 10.0 * std::log10(255.0 * 255.0 / mse);
    RecordProperty("psnr_db", std::to_string(psnr));
    EXPECT_GT(double(covered) / pixels, 0.03) << "the screenshot is (nearly) blank";
    EXPECT_GE(psnr, 40.0);
    EXPECT_LE(double(failing) / pixels, 0.001);
}

TEST_F(ViewWindow, BackgroundParameterizationAndPickedSource) {
    REQUIRE_VIEWER_ENV();
    using namespace ramus;
    const fs::path dir = fresh_dir("pick");
    // Click on a surface pixel of the first frame's view: the covered pixel nearest the centre.
    ramus::frame::RenderedFrame view;
    {
        const geometry::TubeTree tree = geometry::make_demo_vessel_tree();
        const engine::GpuMesh mesh = ramus::frame::upload_mesh(context(), tree.mesh);
        ramus::frame::FrameRenderer renderer(context());
        view = renderer.render(mesh, ramus::frame::demo_frame_options(320, 240));
    }
    int click_x = -1, click_y = -1;
    double best = 1e30;
    for (int y = 0; y < 240; ++y) {
        for (int x = 0; x < 320; ++x) {
            const std::uint8_t* px = &view.rgba[4 * (std::size_t(y) * 320 + x)];
            const double d = std::hypot(x - 160.0, y - 120.0);
            if ((px[0] != 255 || px[1] != 255 || px[2] != 255) && d < best) {
                best = d;
                click_x = x;
                click_y = y;
            }
        }
    }
    ASSERT_GE(click_x, 0) << "the demo view is blank";
    {
        std::ofstream script(dir / "script.txt");
        script << "0 wait\n"                                      // parameterization done
               << "1 click " << click_x << " " << click_y << "\n" // pick a new source
               << "2 wait\n"                                      // its U arrives
               << "3 key s\n";
    }
    const fs::path shot = dir / "shot.png";
    const ViewRun r =
        run_view(dir, "--size 320x240 --frames 5 --validate --verbose --script '" +
                          (dir / "script.txt").string() + "' --screenshot '" + shot.string() +
                          "' --style-out '" + (dir / "style.json").string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("parameterized in"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("new source"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("VUID"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::exists(shot));
}

TEST(ViewScript, ParsesEventsAndRejectsBadLines) {
    using ramus::app::viewer::parse_input_script;
    using ramus::app::viewer::ScriptEvent;
    const auto events = parse_input_script("# c\n0 resize 640 480\n3 drag -4 2.5 # x\n3 key S\n"
                                           "7 scroll -2\n9 click 10 20\n9 wait\n");
    ASSERT_EQ(events.size(), 6u);
    EXPECT_EQ(events[0].kind, ScriptEvent::Kind::resize);
    EXPECT_EQ(events[0].a, 640);
    EXPECT_EQ(events[1].kind, ScriptEvent::Kind::drag);
    EXPECT_EQ(events[1].b, 2.5);
    EXPECT_EQ(events[2].key, "s");
    EXPECT_EQ(events[3].a, -2);
    EXPECT_EQ(events[4].frame, 9u);
    EXPECT_EQ(events[5].kind, ScriptEvent::Kind::wait);
    for (const char* bad : {"x resize 1 1", "1 resize 0 5", "1 resize 2.5 3", "1 jump", "1 key f13",
                            "2 drag 1", "3 key a\n1 key b", "1 drag 1 2 3", "-1 wait"}) {
        EXPECT_THROW(parse_input_script(bad), std::invalid_argument) << bad;
    }
}

TEST(ViewCamera, DragZoomAndReset) {
    ramus::engine::OrbitCameraSpec start;
    ramus::app::viewer::CameraControl c(start);
    c.drag(40, -600); // +10 az, elevation 20 - 150 clamped at -89
    EXPECT_FLOAT_EQ(c.angles().azimuth_deg, start.azimuth_deg + 10.0f);
    EXPECT_FLOAT_EQ(c.angles().elevation_deg, -89.0f);
    EXPECT_EQ(c.spec(10.0f).distance, 0.0f) << "unzoomed keeps framing";
    c.zoom(2);
    EXPECT_NEAR(c.spec(10.0f).distance, 10.0f * 0.81f, 1e-5);
    c.reset();
    EXPECT_EQ(c.angles().azimuth_deg, start.azimuth_deg);
    EXPECT_EQ(c.zoom_factor(), 1.0f);
}

namespace {

struct PrintedView {
    double az = 0, el = 0;
    unsigned w = 0, h = 0, frames = 0;
    glm::vec3 offset{0.0f};
    float distance = 0.0f;
    std::string frame;
};

PrintedView parse_printed(const std::string& out) {
    PrintedView v;
    char frame[32] = {};
    const int n = std::sscanf(out.c_str(),
                              "camera %lf,%lf size %ux%u frames %u offset %f,%f,%f distance %f "
                              "frame %31s",
                              &v.az, &v.el, &v.w, &v.h, &v.frames, &v.offset.x, &v.offset.y,
                              &v.offset.z, &v.distance, frame);
    v.frame = n == 10 ? frame : "";
    return v;
}

/// PSNR over RGB, the fraction of pixels with a channel off by more than 5, and the covered
/// (non-white) fraction of `a`.
struct Compare {
    double psnr = 0.0, failing = 1.0, covered = 0.0;
};

Compare compare(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b,
                std::size_t pixels) {
    std::size_t covered = 0, failing = 0;
    double squared = 0.0;
    for (std::size_t p = 0; p < pixels; ++p) {
        int worst = 0;
        bool white = true;
        for (int c = 0; c < 3; ++c) {
            const int d = int(a[4 * p + c]) - int(b[4 * p + c]);
            squared += double(d) * d;
            worst = std::max(worst, std::abs(d));
            white = white && a[4 * p + c] == 255;
        }
        failing += worst > 5;
        covered += !white;
    }
    const double mse = squared / (3.0 * pixels);
    Compare r;
    r.psnr = mse == 0.0 ? INFINITY : 10.0 * std::log10(255.0 * 255.0 / mse);
    r.failing = double(failing) / pixels;
    r.covered = double(covered) / pixels;
    return r;
}

// The demo tree with an analytic U (height above its lowest point) as a PARAM-like file.
fs::path write_tree_with_u(const fs::path& dir) {
    ramus::geometry::Mesh mesh = ramus::geometry::make_demo_vessel_tree().mesh;
    const double zmin = mesh.V.col(2).minCoeff();
    mesh.vertex_fields["u"] = (mesh.V.col(2).array() - zmin).matrix();
    const fs::path ply = dir / "tree_u.ply";
    ramus::geometry::write_mesh(ply, mesh);
    return ply;
}

// The viewer's screenshot against a headless render: PSNR >= 40 dB, at most 0.1% of the pixels
// off by more than 5, and not blank.
void expect_screenshot_matches(const fs::path& shot, const ramus::frame::RenderedFrame& ref) {
    const ramus::engine::Rgba8Image image = ramus::engine::read_png_rgba(shot);
    ASSERT_EQ(image.width, ref.width);
    const Compare c = compare(image.pixels, ref.rgba, std::size_t{ref.width} * ref.height);
    ::testing::Test::RecordProperty("psnr_db", std::to_string(c.psnr));
    EXPECT_GT(c.covered, 0.03);
    EXPECT_GE(c.psnr, 40.0);
    EXPECT_LE(c.failing, 0.001);
}

glm::vec2 project_px(const ramus::engine::CameraMatrices& c, glm::vec3 p, float w, float h) {
    const glm::vec4 clip = c.projection * c.view * glm::vec4(p, 1.0f);
    return {(clip.x / clip.w * 0.5f + 0.5f) * w, (clip.y / clip.w * 0.5f + 0.5f) * h};
}

} // namespace

// Pan by a scripted middle drag and shift+arrow keys, after a zoom: the screenshot matches a
// headless render with the printed target offset, and the bounds' centre (at the target's
// depth before the pan) moved by exactly the panned pixels.
TEST_F(ViewWindow, ScriptedPanMatchesHeadlessRenderWithTheOffset) {
    REQUIRE_VIEWER_ENV();
    using namespace ramus;
    const fs::path dir = fresh_dir("pan");
    {
        std::ofstream script(dir / "script.txt");
        script << "1 scroll 2\n"        // zoom in (distance 0.81 of the framed one)
                  "2 pan 30 -12\n"      // middle drag: 30 px right, 12 px up
                  "3 key shift+right\n" // +20 px
                  "4 key shift+down\n"; // +20 px down
    }
    const fs::path shot = dir / "shot.png";
    const ViewRun r =
        run_view(dir, "--size 360x270 --frames 6 --param off --validate --script '" +
                          (dir / "script.txt").string() + "' --screenshot '" + shot.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err.find("VUID"), std::string::npos) << r.err;
    const PrintedView v = parse_printed(r.out);
    ASSERT_EQ(v.frame, "shaded") << r.out;
    EXPECT_GT(glm::length(v.offset), 0.0f);

    ramus::frame::FrameOptions options = ramus::frame::demo_frame_options(360, 270);
    options.camera.target_offset = v.offset;
    options.camera.distance = v.distance;
    const geometry::TubeTree tree = geometry::make_demo_vessel_tree();
    ramus::frame::RenderedFrame ref;
    engine::Bounds bounds;
    {
        const engine::GpuMesh mesh = ramus::frame::upload_mesh(context(), tree.mesh);
        bounds = mesh.bounds();
        ramus::frame::FrameRenderer renderer(context());
        ref = renderer.render(mesh, options);
    }
    const engine::Rgba8Image image = engine::read_png_rgba(shot);
    ASSERT_EQ(image.width, 360u);
    ASSERT_EQ(image.height, 270u);
    const Compare c = compare(image.pixels, ref.rgba, std::size_t{360} * 270);
    RecordProperty("psnr_db", std::to_string(c.psnr));
    EXPECT_GT(c.covered, 0.03);
    EXPECT_GE(c.psnr, 40.0);
    EXPECT_LE(c.failing, 0.001);

    // The pan in pixels: 30 + 20 right, -12 + 20 down.
    engine::OrbitCameraSpec unpanned = options.camera;
    unpanned.target_offset = glm::vec3(0.0f);
    const auto before = engine::orbit_camera(unpanned, bounds, 360.0f / 270.0f);
    const auto after = engine::orbit_camera(options.camera, bounds, 360.0f / 270.0f);
    const glm::vec2 p0 = project_px(before, bounds.center(), 360, 270);
    const glm::vec2 p1 = project_px(after, bounds.center(), 360, 270);
    EXPECT_NEAR(p1.x - p0.x, 50.0f, 0.05f);
    EXPECT_NEAR(p1.y - p0.y, 8.0f, 0.05f);
}

// Style keys set live (as the UI sets them), saved with J, read back by `ramus render
// --style-file`'s resolve_style_options: the headless illustrative frame with the saved file
// matches the viewer's screenshot.
TEST_F(ViewWindow, SavedStyleRendersLikeTheViewer) {
    REQUIRE_VIEWER_ENV();
    using namespace ramus;
    const fs::path dir = fresh_dir("style");
    const fs::path ply = write_tree_with_u(dir);
    {
        std::ofstream script(dir / "script.txt");
        script << "1 style style hatching,contour,isolines\n"
                  "1 style hatching-frequency 2.5\n"
                  "2 style contour-colour 0.1,0.5,0.2\n"
                  "2 style contour-chroma false\n"
                  "2 style ink 0.3,0.05,0.05\n"
                  "3 style base-colour 0.8,0.7,0.3\n"
                  "3 style line-width 2.5\n"
                  "4 key j\n";
    }
    const fs::path shot = dir / "shot.png", style = dir / "saved.json";
    const ViewRun r =
        run_view(dir, "'" + ply.string() +
                          "' --up z --size 320x240 --frames 6 --param off --validate --script '" +
                          (dir / "script.txt").string() + "' --screenshot '" + shot.string() +
                          "' --style-out '" + style.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err.find("VUID"), std::string::npos) << r.err;
    const PrintedView v = parse_printed(r.out);
    ASSERT_EQ(v.frame, "styled") << r.out;
    ASSERT_TRUE(fs::exists(style));

    app::StyleFlags flags;
    flags.style_file = style.string();
    const ramus::frame::StyleSettings options = app::resolve_style_options(flags);
    EXPECT_EQ(options.params.styles, ramus::frame::parse_style_list("hatching,contour,isolines"));
    EXPECT_FLOAT_EQ(options.params.line_width, 2.5f);
    const geometry::Mesh back = geometry::read_mesh(ply);
    ramus::frame::FrameOptions fo = ramus::frame::demo_frame_options(320, 240);
    ramus::frame::RenderedFrame ref;
    {
        const engine::GpuMesh gpu = ramus::frame::upload_mesh(context(), back);
        ramus::frame::FrameRenderer renderer(context());
        ref = renderer.render_styled(gpu, ramus::frame::resolve_vertex_scalar(back, options.scalar),
                                     fo, options);
    }
    expect_screenshot_matches(shot, ref);
}

TEST_F(ViewWindow, CoherentVSwitchedLiveSettlesToThePerFrameV) {
    REQUIRE_VIEWER_ENV();
    using namespace ramus;
    const fs::path dir = fresh_dir("coherent");
    const fs::path ply = write_tree_with_u(dir);
    {
        // Coherent V switched on live, the camera dragged (V carried between frames), then
        // still for four frames: the last one must show the per-frame V of its view.
        std::ofstream script(dir / "script.txt");
        script << "1 style style hatching\n"
                  "2 style v-mode coherent\n"
                  "3 drag 8 0\n"
                  "4 drag 8 0\n"
                  "5 drag 8 0\n";
    }
    const fs::path shot = dir / "shot.png";
    const ViewRun r =
        run_view(dir, "'" + ply.string() +
                          "' --up z --size 320x240 --frames 9 --param off --validate --script '" +
                          (dir / "script.txt").string() + "' --screenshot '" + shot.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err.find("VUID"), std::string::npos) << r.err;
    const PrintedView v = parse_printed(r.out);
    ASSERT_EQ(v.frame, "styled") << r.out;
    const geometry::Mesh back = geometry::read_mesh(ply);
    ramus::frame::FrameOptions fo = ramus::frame::demo_frame_options(320, 240);
    fo.camera.azimuth_deg = float(v.az);
    fo.camera.elevation_deg = float(v.el);
    fo.camera.distance = v.distance;
    fo.camera.target_offset = v.offset;
    const ramus::frame::StyleSettings style =
        ramus::frame::make_style_settings({}, {{"style", "hatching"}});
    ramus::frame::RenderedFrame ref;
    {
        const engine::GpuMesh gpu = ramus::frame::upload_mesh(context(), back);
        ramus::frame::FrameRenderer renderer(context());
        ref = renderer.render_styled(gpu, ramus::frame::resolve_vertex_scalar(back, ""), fo, style);
    }
    expect_screenshot_matches(shot, ref);
}
