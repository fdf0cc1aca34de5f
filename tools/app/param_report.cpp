#include "tools/app/param_report.h"

#include "geometry/error.h"
#include "geometry/io/read_mesh.h"
#include "geometry/io/write_mesh.h"

#include <chrono>
#include <stdexcept>

namespace ramus::app {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

} // namespace

ParamResult run_param(const ParamRequest& request, const geometry::ParameterizeProgress& progress) {
    const auto t_start = Clock::now();
    auto report = [&](std::string_view stage, float fraction) {
        if (progress) {
            progress(stage, fraction);
        }
    };
    ParamResult r;
    report("reading", 0.0f);
    r.mesh = geometry::read_mesh(request.mesh);
    report("cleaning", 0.5f * kLoadShare);
    const long input_vertices = static_cast<long>(r.mesh.V.rows());
    geometry::CleanOptions clean_options;
    clean_options.components = request.components;
    clean_options.keep_topology = true; // parameterize takes it (no second build)
    r.clean = geometry::clean_mesh(r.mesh, clean_options);
    r.boundary_loops = r.clean.boundary_loops;
    r.load_ms = ms_since(t_start);

    geometry::ParameterizeOptions options;
    options.u = request.options;
    options.use_threads(request.threads);
    options.reusable = request.reusable;
    if (request.root) {
        options.root =
            geometry::cleaned_vertex_index(r.clean, input_vertices, *request.root, "--root");
    }
    r.param = geometry::parameterize(r.mesh, std::move(r.clean.topology), options,
                                     [&](std::string_view stage, float f) {
                                         report(stage, kLoadShare + (1.0f - kLoadShare) * f);
                                     });
    report("vessel tree", 1.0f);
    const auto t_tree = Clock::now();
    r.tree = r.param.vessel_tree(r.mesh);
    r.tree_ms = ms_since(t_tree);
    r.total_ms = ms_since(t_start);
    return r;
}

nlohmann::json param_report_json(const ParamResult& r) {
    using nlohmann::json;
    auto position = [&](int v) {
        return json::array({r.mesh.V(v, 0), r.mesh.V(v, 1), r.mesh.V(v, 2)});
    };
    const geometry::Parameterization& p = r.param;
    json report;
    report["mesh"] = {{"vertices", r.mesh.V.rows()},
                      {"triangles", r.mesh.F.rows()},
                      {"components", r.clean.components_kept},
                      {"boundary_loops", r.boundary_loops}};
    const int root = p.root;
    report["root"] = {{"vertex", root},
                      {"position", root >= 0 ? position(root) : json::array()},
                      {"source", p.root_source}};
    report["source"] = {{"kind", p.source_kind}, {"vertices", p.source_vertices()}};
    report["u_critical"] = {{"minima", p.critical.minima},
                            {"maxima", p.critical.maxima},
                            {"saddles", p.critical.saddles}};
    json endpoints = json::array();
    for (int v : p.endpoints) {
        endpoints.push_back({{"vertex", v}, {"position", position(v)}});
    }
    report["endpoints"] = endpoints;
    report["features"] = {{"endpoints", p.feature_endpoints}, {"branch_points", p.branch_points}};
    if (p.roots.size() > 1) {
        json roots = json::array();
        for (int v : p.roots) {
            roots.push_back({{"vertex", v}, {"position", position(v)}});
        }
        report["component_roots"] = roots; // one per component (extension)
    }
    report["fallback_roots"] = p.fallback_roots; // components without detected end-points
    // Root detection's simplified proxy (extension): its triangles, 0 where none was used.
    report["root_detection"] = {{"proxy_triangles", p.root_proxy_triangles}};
    // The vessel tree from U (extension; the whole tree: --tree FILE.json).
    report["tree"] = {{"nodes", r.tree.nodes.size()},
                      {"junctions", r.tree.count(geometry::VesselNodeKind::junction)},
                      {"ends", r.tree.count(geometry::VesselNodeKind::end)},
                      {"branches", r.tree.branches.size()}};
    const geometry::ParameterizeTimings& t = p.timings;
    report["timings_ms"] = {{"load", r.load_ms},
                            {"geodesic", t.geodesic},
                            {"curvature", t.curvature},
                            {"field", t.field},
                            {"poisson", t.poisson},
                            {"contraction", t.contraction},
                            {"sphere_test", t.sphere_test},
                            {"root_curvature", t.root_curvature},
                            {"root_proxy", t.root_proxy},
                            {"features", t.features},
                            {"tree", r.tree_ms},
                            {"total", r.total_ms}};
    const geometry::CleanReport& c = r.clean;
    report["cleaning"] = {{"vertices_in", c.vertices_in},
                          {"triangles_in", c.faces_in},
                          {"vertices_welded", c.vertices_welded},
                          {"vertices_removed_unreferenced", c.vertices_removed_unreferenced},
                          {"triangles_removed_degenerate", c.faces_removed_degenerate},
                          {"triangles_removed_duplicate", c.faces_removed_duplicate},
                          {"triangles_removed_components", c.faces_removed_components},
                          {"non_manifold_edges", c.non_manifold_edges},
                          {"non_manifold_vertices", c.non_manifold_vertices},
                          {"vertices_split", c.vertices_split},
                          {"vertices_added", c.vertices_added},
                          {"components_found", c.components},
                          {"triangles_flipped", c.faces_flipped},
                          {"triangles_flipped_to_outward", c.faces_flipped_to_outward},
                          {"boundary_edges", c.boundary_edges}};
    // The copies a non-manifold split added, each with the input vertex it stands for (the
    // other written vertices keep a one-to-one relation to cleaned input vertices).
    json copies = json::array();
    for (Eigen::Index v = 0; v < c.input_vertex.size(); ++v) {
        const int in = c.input_vertex[v];
        if (in >= 0 && in < c.vertex_map.size() && c.vertex_map[in] != v) {
            copies.push_back(json::array({v, in}));
        }
    }
    report["cleaning"]["split_copies"] = copies;
    return report;
}

} // namespace ramus::app
