#include "tools/app/bench_mesh.h"

#include "geometry/mesh/mesh_scale.h"
#include "geometry/shapes/tube_tree.h"
#include "passes/frame/demo_scene.h"
#include "tools/app/cli_options.h"
#include "tools/app/param_report.h"

#include <filesystem>

namespace ramus::app {

BenchMesh load_bench_mesh(const std::string& spec, const std::string& up,
                          const std::string& camera) {
    BenchMesh m;
    m.name = spec;
    if (spec == "demo") {
        frame::DemoScene scene = frame::make_demo_scene(geometry::make_demo_vessel_tree());
        m.label = "demo";
        m.mesh = std::move(scene.mesh);
        m.scalar = std::move(scene.scalar);
        m.options = frame::demo_frame_options(0, 0);
        m.options.vessel_radius = scene.scale.radius;
    } else {
        ParamRequest request;
        request.mesh = spec;
        request.components = geometry::ComponentSelection::all;
        request.reusable = false;
        ParamResult result = run_param(request);
        m.label = std::filesystem::path(spec).filename().string();
        m.mesh = std::move(result.mesh);
        m.mesh.vertex_fields["u"] = result.param.U;
        m.mesh.vertex_fields[geometry::kBranchField] = result.tree.branch.cast<double>();
        m.options.camera.up = parse_up_axis(up);
        m.options.vessel_radius = geometry::measure_mesh(m.mesh.V, m.mesh.F).radius;
    }
    if (!camera.empty()) {
        const engine::UpAxis axis = m.options.camera.up;
        m.options.camera = parse_camera(camera);
        m.options.camera.up = axis;
    }
    return m;
}

} // namespace ramus::app
