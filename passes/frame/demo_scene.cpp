#include "passes/frame/demo_scene.h"

#include "geometry/param/parameterize.h"

namespace ramus::frame {

FrameOptions demo_frame_options(std::uint32_t width, std::uint32_t height) {
    FrameOptions options;
    options.width = width;
    options.height = height;
    options.camera.up = engine::UpAxis::Z; // the generated trees grow along +Z
    return options;
}

DemoScene make_demo_scene(const geometry::TubeTree& tree) {
    DemoScene scene;
    scene.mesh = tree.mesh;
    geometry::ParameterizeOptions options;
    options.features = false;
    const geometry::Parameterization p = geometry::parameterize(scene.mesh, options);
    scene.root = p.root;
    scene.mesh.vertex_fields["u"] = p.U;
    scene.scalar.resize(static_cast<std::size_t>(tree.local_radius.size()));
    for (std::size_t i = 0; i < scene.scalar.size(); ++i) {
        scene.scalar[i] = static_cast<float>(tree.local_radius(static_cast<Eigen::Index>(i)));
    }
    scene.scale = geometry::measure_mesh(scene.mesh.V, scene.mesh.F);
    return scene;
}

} // namespace ramus::frame
