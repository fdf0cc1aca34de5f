// The overlay's projection against the GPU frame: a marker at the front-most vertex of a sphere
// lands on a surface pixel of the rendered frame, a point beside the sphere on background.
#include "tests/engine/vk_test_fixture.h"

#include "engine/scene/orbit_camera.h"
#include "geometry/shapes/primitives.h"
#include "passes/frame/demo_scene.h"
#include "passes/frame/feature_markers.h"
#include "passes/frame/frame_renderer.h"
#include "passes/frame/scene_mesh.h"

#include <gtest/gtest.h>

namespace ramus::frame {
namespace {

class FeatureOverlayFrame : public ramus::test::VulkanTest {};

TEST_F(FeatureOverlayFrame, MarkerPixelIsOnTheRenderedSurface) {
    // A small sphere off the box centre (a big flat patch keeps the box, and so the camera,
    // centred elsewhere), so that a wrong y or x flip would miss it.
    geometry::Mesh mesh = geometry::make_icosphere(0.25, 3);
    mesh.V.rowwise() += Eigen::RowVector3d(0.6, 0.5, 0.0);
    geometry::Mesh frame_box = geometry::make_icosphere(0.05, 1);
    frame_box.V.rowwise() += Eigen::RowVector3d(-1.0, -1.0, 0.0);
    geometry::Mesh both;
    both.V.resize(mesh.V.rows() + frame_box.V.rows(), 3);
    both.V << mesh.V, frame_box.V;
    both.F.resize(mesh.F.rows() + frame_box.F.rows(), 3);
    both.F << mesh.F, (frame_box.F.array() + static_cast<int>(mesh.V.rows())).matrix();

    FrameOptions options;
    options.width = 320;
    options.height = 240;
    options.camera.azimuth_deg = 0.0f;
    options.camera.elevation_deg = 0.0f;
    RenderedFrame frame;
    engine::CameraMatrices camera;
    {
        const engine::GpuMesh gpu = upload_mesh(context(), both);
        FrameRenderer renderer(context());
        frame = renderer.render(gpu, options);
        camera = engine::orbit_camera(options.camera, gpu.bounds(),
                                      float(options.width) / float(options.height));
    }
    auto at = [&](double x, double y) {
        const std::uint8_t* p =
            frame.rgba.data() + (std::size_t(y) * frame.width + std::size_t(x)) * 4;
        return std::array<std::uint8_t, 3>{p[0], p[1], p[2]};
    };
    const std::array<std::uint8_t, 3> background = at(2, 2);
    // Eye on +Z: the sphere's front pole faces it.
    const ScreenPoint pole =
        project_to_pixel(camera, frame.width, frame.height, Eigen::Vector3d(0.6, 0.5, 0.25));
    ASSERT_TRUE(pole.in_front);
    EXPECT_NE(at(pole.x, pole.y), background);
    // Mirrored in y or x, the sphere is not there.
    EXPECT_EQ(at(pole.x, frame.height - 1 - pole.y), background);
    EXPECT_EQ(at(frame.width - 1 - pole.x, pole.y), background);
    // The marker is drawn there, visible (the pole is on the surface facing the eye).
    RenderedFrame marked = frame;
    OverlayOptions opt;
    opt.legend = false;
    const OverlayStats st = draw_feature_overlay(
        marked, camera, both, {{Eigen::Vector3d(0.6, 0.5, 0.25), MarkerKind::root}}, opt);
    EXPECT_EQ(st.visible, 1);
    const std::uint8_t* p =
        marked.rgba.data() + (std::size_t(pole.y) * marked.width + std::size_t(pole.x)) * 4;
    EXPECT_EQ((std::array<std::uint8_t, 3>{p[0], p[1], p[2]}), marker_colour(MarkerKind::root));
}

} // namespace
} // namespace ramus::frame
