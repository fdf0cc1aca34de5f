// Feature markers over a frame (passes/frame/feature_markers.h): projection with the frame's
// camera, markers at the projected pixel of known points, hidden markers drawn hollow, the PLY
// flags.
#include "engine/core/error.h"
#include "passes/frame/feature_markers.h"

#include "engine/scene/orbit_camera.h"
#include "geometry/io/write_mesh.h"

#include <cmath>
#include <gtest/gtest.h>
#include <stdexcept>

namespace ramus::frame {
namespace {

constexpr std::uint32_t kW = 320;
constexpr std::uint32_t kH = 240;

RenderedFrame blank_frame(std::uint8_t grey = 40) {
    RenderedFrame f;
    f.width = kW;
    f.height = kH;
    f.rgba.assign(std::size_t(kW) * kH * 4, grey);
    for (std::size_t i = 3; i < f.rgba.size(); i += 4) {
        f.rgba[i] = 255;
    }
    return f;
}

std::array<std::uint8_t, 3> pixel(const RenderedFrame& f, int x, int y) {
    const std::uint8_t* p = f.rgba.data() + (std::size_t(y) * f.width + std::size_t(x)) * 4;
    return {p[0], p[1], p[2]};
}

// A unit box around the origin (the bounds the camera frames).
engine::CameraMatrices camera_for_box(float azimuth, float elevation) {
    engine::OrbitCameraSpec spec;
    spec.azimuth_deg = azimuth;
    spec.elevation_deg = elevation;
    engine::Bounds bounds;
    bounds.min = glm::vec3(-1.0f);
    bounds.max = glm::vec3(1.0f);
    return engine::orbit_camera(spec, bounds, float(kW) / float(kH));
}

// One far-away triangle: an occluder that hides nothing in front of the camera.
geometry::Mesh far_triangle() {
    geometry::Mesh m;
    m.V.resize(3, 3);
    m.V << 100, 100, 100, 101, 100, 100, 100, 101, 100;
    m.F.resize(1, 3);
    m.F << 0, 1, 2;
    return m;
}

TEST(FeatureOverlay, ProjectsTheBoxCentreToTheImageCentreAndUpToTheTop) {
    const engine::CameraMatrices cam = camera_for_box(30.0f, 20.0f);
    // The orbit camera looks at the box centre: it lands on the image centre.
    const ScreenPoint c = project_to_pixel(cam, kW, kH, Eigen::Vector3d::Zero());
    ASSERT_TRUE(c.in_front);
    EXPECT_NEAR(c.x, kW / 2.0, 1e-3);
    EXPECT_NEAR(c.y, kH / 2.0, 1e-3);
    EXPECT_NEAR(c.depth, cam.distance, 1e-4 * cam.distance);
    // World +Y is up on screen (rows top first): a point above the centre has a smaller y.
    const ScreenPoint up = project_to_pixel(cam, kW, kH, Eigen::Vector3d(0.0, 0.5, 0.0));
    EXPECT_LT(up.y, c.y - 1.0);
    EXPECT_NEAR(up.x, c.x, 1e-3);
    // Azimuth 0 puts the eye on +Z: world +X is to the right.
    const engine::CameraMatrices front = camera_for_box(0.0f, 0.0f);
    const ScreenPoint right = project_to_pixel(front, kW, kH, Eigen::Vector3d(0.5, 0.0, 0.0));
    EXPECT_GT(right.x, kW / 2.0 + 1.0);
    EXPECT_NEAR(right.y, kH / 2.0, 1e-3);
    // Behind the eye: not in front.
    const Eigen::Vector3d eye(cam.eye.x, cam.eye.y, cam.eye.z);
    EXPECT_FALSE(project_to_pixel(cam, kW, kH, 2.0 * eye).in_front);
}

TEST(FeatureOverlay, MarkerLandsAtTheProjectedPixelOfItsVertex) {
    const engine::CameraMatrices cam = camera_for_box(30.0f, 20.0f);
    const Eigen::Vector3d vertex(0.4, -0.3, 0.2);
    const ScreenPoint s = project_to_pixel(cam, kW, kH, vertex);
    RenderedFrame frame = blank_frame();
    OverlayOptions opt;
    opt.radius_px = 6.0;
    opt.legend = false;
    const OverlayStats st =
        draw_feature_overlay(frame, cam, far_triangle(), {{vertex, MarkerKind::root}}, opt);
    EXPECT_EQ(st.visible, 1);
    EXPECT_EQ(st.hidden, 0);
    const int px = static_cast<int>(s.x);
    const int py = static_cast<int>(s.y);
    EXPECT_EQ(pixel(frame, px, py), marker_colour(MarkerKind::root));
    // The root disc has radius 1.4 × 6 px: inside it, the colour; well outside, untouched.
    EXPECT_EQ(pixel(frame, px + 5, py), marker_colour(MarkerKind::root));
    EXPECT_EQ(pixel(frame, px, py - 5), marker_colour(MarkerKind::root));
    const std::array<std::uint8_t, 3> background{40, 40, 40};
    EXPECT_EQ(pixel(frame, px + 14, py), background);
    EXPECT_EQ(pixel(frame, px, py + 14), background);
    // Everything else in the frame is untouched.
    int changed = 0;
    for (int y = 0; y < static_cast<int>(kH); ++y) {
        for (int x = 0; x < static_cast<int>(kW); ++x) {
            changed += pixel(frame, x, y) != background ? 1 : 0;
        }
    }
    EXPECT_GT(changed, 150); // π·(8.4 + 1.5)² ≈ 300 pixels with the outline
    EXPECT_LT(changed, 400);
}

TEST(FeatureOverlay, HiddenMarkersAreHollow) {
    const engine::CameraMatrices cam = camera_for_box(0.0f, 0.0f); // eye on +Z
    const Eigen::Vector3d behind(0.0, 0.0, -0.5);
    // A wall at z = 0.5 between the eye and the marker.
    geometry::Mesh wall;
    wall.V.resize(4, 3);
    wall.V << -1, -1, 0.5, 1, -1, 0.5, 1, 1, 0.5, -1, 1, 0.5;
    wall.F.resize(2, 3);
    wall.F << 0, 1, 2, 0, 2, 3;
    const Eigen::Vector3d eye(cam.eye.x, cam.eye.y, cam.eye.z);
    EXPECT_EQ(marker_visibility(wall, eye, {{behind, MarkerKind::end_point}}, 1e-3),
              std::vector<char>{0});
    EXPECT_EQ(
        marker_visibility(wall, eye, {{Eigen::Vector3d(0, 0, 0.9), MarkerKind::end_point}}, 1e-3),
        std::vector<char>{1});
    RenderedFrame frame = blank_frame();
    OverlayOptions opt;
    opt.radius_px = 10.0;
    opt.legend = false;
    const OverlayStats st =
        draw_feature_overlay(frame, cam, wall, {{behind, MarkerKind::detected_end_point}}, opt);
    EXPECT_EQ(st.hidden, 1);
    const ScreenPoint s = project_to_pixel(cam, kW, kH, behind);
    const int px = static_cast<int>(s.x);
    const int py = static_cast<int>(s.y);
    // Centre untouched (hollow), the ring (radius 10, width 3) tinted towards magenta.
    EXPECT_EQ(pixel(frame, px, py), (std::array<std::uint8_t, 3>{40, 40, 40}));
    const auto ring = pixel(frame, px + 8, py);
    EXPECT_GT(ring[0], 120);
    EXPECT_LT(ring[1], 40);
    EXPECT_GT(ring[2], 120);
}

TEST(FeatureOverlay, LegendAlongTheBottomEdge) {
    const engine::CameraMatrices cam = camera_for_box(30.0f, 20.0f);
    RenderedFrame frame = blank_frame();
    draw_feature_overlay(frame, cam, far_triangle(),
                         {{Eigen::Vector3d::Zero(), MarkerKind::root},
                          {Eigen::Vector3d(0.5, 0, 0), MarkerKind::branch_point}});
    // The legend strip is whitened (80% white over grey 40): 212, text pixels dark.
    int light = 0;
    int dark = 0;
    for (int x = 0; x < static_cast<int>(kW); ++x) {
        const auto p = pixel(frame, x, kH - 2);
        light += p[0] == 212 ? 1 : 0;
    }
    for (int y = static_cast<int>(kH) - 12; y < static_cast<int>(kH); ++y) {
        for (int x = 0; x < static_cast<int>(kW); ++x) {
            dark += pixel(frame, x, y)[0] == 20 ? 1 : 0;
        }
    }
    EXPECT_GT(light, static_cast<int>(kW) / 2);
    EXPECT_GT(dark, 50);
    EXPECT_EQ(pixel(frame, 5, 5), (std::array<std::uint8_t, 3>{40, 40, 40}));
}

TEST(FeatureOverlay, MarkersFromTheParamFeatureField) {
    geometry::Mesh mesh;
    mesh.V.resize(5, 3);
    mesh.V << 0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0, 4, 0, 0;
    mesh.F.resize(1, 3);
    mesh.F << 0, 1, 2;
    EXPECT_THROW((void)markers_from_feature_field(mesh), ramus::engine::Error);
    Eigen::VectorXd flags(5);
    flags << 0, 1, 2, 3, 1;
    mesh.vertex_fields[geometry::kFeatureField] = flags;
    const std::vector<FeatureMarker> m = markers_from_feature_field(mesh);
    ASSERT_EQ(m.size(), 4u);
    EXPECT_EQ(m[0].kind, MarkerKind::end_point);
    EXPECT_EQ(m[0].position, Eigen::Vector3d(1, 0, 0));
    EXPECT_EQ(m[1].kind, MarkerKind::branch_point);
    EXPECT_EQ(m[2].kind, MarkerKind::root);
    EXPECT_EQ(m[2].position, Eigen::Vector3d(3, 0, 0));
    EXPECT_EQ(m[3].kind, MarkerKind::end_point);
    flags[0] = 7;
    mesh.vertex_fields[geometry::kFeatureField] = flags;
    EXPECT_THROW((void)markers_from_feature_field(mesh), ramus::engine::Error);
}

TEST(FeatureOverlay, TextUsesTheFont) {
    RenderedFrame frame = blank_frame(0);
    // "I": top row 01110 → three lit pixels at columns 1..3 of the glyph, scale 2.
    const int w = draw_text(frame, 10, 10, "I", 2, {255, 255, 255});
    EXPECT_EQ(w, 12);
    EXPECT_EQ(pixel(frame, 10, 10)[0], 0);
    EXPECT_EQ(pixel(frame, 12, 10)[0], 255);
    EXPECT_EQ(pixel(frame, 17, 11)[0], 255);
    EXPECT_EQ(pixel(frame, 18, 10)[0], 0);
    // The stem (column 2) runs down all 7 rows.
    EXPECT_EQ(pixel(frame, 14, 10 + 2 * 6)[0], 255);
}

} // namespace
} // namespace ramus::frame
