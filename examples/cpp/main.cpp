// Parameterizes a mesh (a file, or the generated Y tree without one) and renders its hatched
// illustrative frame to a PNG, through the installed libraries only:
//   ramus_example [MESH] [OUT.png]      (default OUT: example.png)
// Exit 0 on success; 1 with one `ramus_example: error:` line; 77 without a Vulkan device.
#include "engine/vulkan/context.h"
#include "geometry/io/read_mesh.h"
#include "geometry/mesh/clean.h"
#include "geometry/mesh/mesh_scale.h"
#include "geometry/param/parameterize.h"
#include "geometry/shapes/tube_tree.h"
#include "passes/frame/frame_renderer.h"
#include "passes/frame/scene_mesh.h"
#include "passes/frame/style_settings.h"

#include <cstdio>
#include <exception>
#include <string>

int main(int argc, char** argv) {
    using namespace ramus;
    try {
        geometry::Mesh mesh;
        if (argc > 1) {
            mesh = geometry::read_mesh(argv[1]);
            geometry::clean_mesh(mesh);
        } else {
            mesh = geometry::make_tube_tree(geometry::TubeShape::y).mesh;
        }
        const std::string out = argc > 2 ? argv[2] : "example.png";
        const geometry::Parameterization p = geometry::parameterize(mesh);
        std::printf("root %d (%s source, %d vertices), U minima %d, %zu branches\n", p.root,
                    p.source_kind.c_str(), p.source_vertices(), p.critical.minima,
                    p.vessel_tree(mesh).branches.size());
        mesh.vertex_fields["u"] = p.U;
        if (!engine::vulkan_device_available()) {
            std::printf("ramus_example: no Vulkan device, no picture\n");
            return 77;
        }
        engine::Context context(engine::ContextConfig{});
        frame::FrameRenderer renderer(context);
        const engine::GpuMesh gpu = frame::upload_mesh(context, mesh, "u");
        frame::FrameOptions options;
        options.width = 800;
        options.height = 600;
        options.vessel_radius = geometry::measure_mesh(mesh.V, mesh.F).radius;
        const frame::StyleSettings style = frame::make_style_settings({}, {{"style", "hatching"}});
        const frame::RenderedFrame f = renderer.render_styled(
            gpu, frame::resolve_vertex_scalar(mesh, frame::style_scalar_spec(style)), options,
            style);
        frame::write_frame_png(out, f);
        std::printf("%s: %ux%u\n", out.c_str(), f.width, f.height);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "ramus_example: error: %s\n", e.what());
        return 1;
    }
}
