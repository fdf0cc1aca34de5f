#include "tools/app/param_report.h"

#include "geometry/error.h"
#include "geometry/io/read_mesh.h"
#include "geometry/io/write_mesh.h"
#include "geometry/mesh/topology.h"

#include <chrono>
#include <cstdlib>
#include <limits>
#include <malloc.h>
#include <stdexcept>
#include <sys/mman.h>

namespace ramus::app {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

} // namespace

void prepare_heap(std::size_t expected_bytes) {
    // Large blocks from the heap and no trimming: freed solver temporaries are reused in place
    // instead of being unmapped and faulted in again.
    mallopt(M_MMAP_THRESHOLD, 32 << 20); // the largest value glibc accepts
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    mallopt(M_TOP_PAD, 64 << 20);
    if (expected_bytes == 0) {
        return;
    }
    // One large block, advised as huge pages and freed at once: the heap keeps the range (no
    // trim), so later allocations land on 2 MiB pages — one fault per 2 MiB instead of per 4 KiB.
    void* block = std::malloc(expected_bytes);
    if (block != nullptr) {
        const auto page = static_cast<std::uintptr_t>(2 << 20);
        const auto begin = (reinterpret_cast<std::uintptr_t>(block) + page - 1) & ~(page - 1);
        const auto end = (reinterpret_cast<std::uintptr_t>(block) + expected_bytes) & ~(page - 1);
        if (end > begin) {
            madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
        }
        std::free(block);
    }
}

ParamResult run_param(const ParamRequest& request) {
    const auto t_start = Clock::now();
    ParamResult r;
    geometry::Mesh mesh = geometry::read_mesh(request.mesh);
    const long input_vertices = static_cast<long>(mesh.V.rows());
    geometry::CleanOptions clean_options;
    clean_options.components = request.components;
    r.clean = geometry::clean_mesh(mesh, clean_options);
    r.boundary_loops = r.clean.boundary_loops;
    r.timings.load = ms_since(t_start);

    if (!request.root) {
        throw std::invalid_argument(
            "--root auto needs root detection (geometry/features/root_detection.h), which is not "
            "built yet: give a vertex index with --root VERTEX");
    }
    const long user_root = *request.root;
    if (user_root < 0 || user_root >= input_vertices) {
        throw std::invalid_argument("--root " + std::to_string(user_root) +
                                    " is out of range (the mesh has " +
                                    std::to_string(input_vertices) + " vertices)");
    }
    const int root = r.clean.vertex_map.size() == input_vertices ? r.clean.vertex_map[user_root]
                                                                 : static_cast<int>(user_root);
    if (root < 0) {
        throw std::invalid_argument("--root " + std::to_string(user_root) +
                                    " was removed by cleaning (unreferenced vertex or a dropped "
                                    "component; try --component all)");
    }
    r.root_source = "user";

    // Each connected component is parameterized from its own root.
    const geometry::Topology topology(mesh.F, mesh.V.rows());
    const int components = topology.component_count();
    const Eigen::VectorXi& vcomp = topology.vertex_components();
    const Eigen::VectorXi& fcomp = topology.face_components();
    r.G = Eigen::VectorXd::Constant(mesh.V.rows(), std::numeric_limits<double>::infinity());
    r.U = r.G;
    for (int c = 0; c < components; ++c) {
        if (vcomp[root] != c) {
            throw std::invalid_argument(
                std::to_string(components) +
                " components kept: each needs its own root, which needs --root auto (root "
                "detection is not built yet); use --component largest");
        }
        geometry::Mesh part;
        std::vector<int> to_part(static_cast<size_t>(mesh.V.rows()), -1), to_mesh;
        if (components == 1) {
            part.V = mesh.V;
            part.F = mesh.F;
        } else {
            for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
                if (vcomp[v] == c) {
                    to_part[v] = static_cast<int>(to_mesh.size());
                    to_mesh.push_back(static_cast<int>(v));
                }
            }
            part.V.resize(static_cast<Eigen::Index>(to_mesh.size()), 3);
            for (size_t i = 0; i < to_mesh.size(); ++i) {
                part.V.row(static_cast<Eigen::Index>(i)) = mesh.V.row(to_mesh[i]);
            }
            part.F.resize((fcomp.array() == c).count(), 3);
            Eigen::Index k = 0;
            for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
                if (fcomp[f] == c) {
                    part.F.row(k++) << to_part[mesh.F(f, 0)], to_part[mesh.F(f, 1)],
                        to_part[mesh.F(f, 2)];
                }
            }
        }
        const int part_root = components == 1 ? root : to_part[root];
        const geometry::UResult u = geometry::compute_u(part, part_root, request.options);
        for (Eigen::Index v = 0; v < part.V.rows(); ++v) {
            const Eigen::Index dst = components == 1 ? v : to_mesh[static_cast<size_t>(v)];
            r.G[dst] = u.G[v];
            r.U[dst] = u.U[v];
        }
        r.roots.push_back(root);
        r.timings.geodesic += u.timings.geodesic;
        r.timings.curvature += u.timings.curvature;
        r.timings.field += u.timings.field;
        r.timings.poisson += u.timings.poisson;
    }
    r.feature.assign(static_cast<size_t>(mesh.V.rows()),
                     static_cast<std::uint8_t>(geometry::Feature::none));
    for (int v : r.roots) {
        r.feature[v] = static_cast<std::uint8_t>(geometry::Feature::root);
    }
    r.mesh = std::move(mesh);
    r.timings.total = ms_since(t_start);
    return r;
}

nlohmann::json param_report_json(const ParamResult& r) {
    using nlohmann::json;
    auto position = [&](int v) {
        return json::array({r.mesh.V(v, 0), r.mesh.V(v, 1), r.mesh.V(v, 2)});
    };
    json report;
    report["mesh"] = {{"vertices", r.mesh.V.rows()},
                      {"triangles", r.mesh.F.rows()},
                      {"components", r.clean.components_kept},
                      {"boundary_loops", r.boundary_loops}};
    const int root = r.roots.empty() ? -1 : r.roots.front();
    report["root"] = {{"vertex", root},
                      {"position", root >= 0 ? position(root) : json::array()},
                      {"source", r.root_source}};
    report["endpoints"] = json::array();
    report["features"] = {{"endpoints", json::array()}, {"branch_points", json::array()}};
    report["timings_ms"] = {{"load", r.timings.load},
                            {"geodesic", r.timings.geodesic},
                            {"curvature", r.timings.curvature},
                            {"field", r.timings.field},
                            {"poisson", r.timings.poisson},
                            {"contraction", r.timings.contraction},
                            {"sphere_test", r.timings.sphere_test},
                            {"total", r.timings.total}};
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
                          {"components_found", c.components},
                          {"triangles_flipped", c.faces_flipped},
                          {"triangles_flipped_to_outward", c.faces_flipped_to_outward},
                          {"boundary_edges", c.boundary_edges}};
    return report;
}

} // namespace ramus::app
