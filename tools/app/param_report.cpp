#include "tools/app/param_report.h"

#include "geometry/error.h"
#include "geometry/features/root_detection.h"
#include "geometry/features/u_features.h"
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
    // Every block from the brk heap (glibc caps M_MMAP_THRESHOLD at 32 MiB, so mmap is turned off
    // instead) and no trimming: freed solver temporaries are reused in place instead of being
    // unmapped and faulted in again.
    mallopt(M_MMAP_MAX, 0);
    // −1: never trim (a finite threshold below the reservation would hand the whole advised
    // block back to the kernel at the free() below, and the huge pages with it).
    mallopt(M_TRIM_THRESHOLD, -1);
    // One arena for every thread: the curvature and factorization workers then allocate from the
    // prepared (huge-page, never trimmed) main heap instead of fresh mmap'd arenas that fault in
    // 4 KiB at a time. The threads allocate rarely and in large blocks: no lock contention.
    mallopt(M_ARENA_MAX, 1);
    mallopt(M_TOP_PAD, 16 << 20);
    if (expected_bytes == 0) {
        return;
    }
    // Grow the heap once and advise the range as huge pages, then free it: the heap keeps it
    // (no trim), so later allocations land on 2 MiB pages — one fault per 2 MiB instead of per
    // 4 KiB. Untouched, it costs no resident memory.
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

    int user_root = -1; // cleaned-mesh index
    if (request.root) {
        const long given = *request.root;
        if (given < 0 || given >= input_vertices) {
            throw std::invalid_argument("--root " + std::to_string(given) +
                                        " is out of range (the mesh has " +
                                        std::to_string(input_vertices) + " vertices)");
        }
        user_root = r.clean.vertex_map.size() == input_vertices ? r.clean.vertex_map[given]
                                                                : static_cast<int>(given);
        if (user_root < 0) {
            throw std::invalid_argument("--root " + std::to_string(given) +
                                        " was removed by cleaning (unreferenced vertex or a "
                                        "dropped component; try --component all)");
        }
    }
    r.root_source = request.root ? "user" : "auto";

    // Each connected component is parameterized from its own root.
    const geometry::Topology topology(mesh.F, mesh.V.rows());
    const int components = topology.component_count();
    const Eigen::VectorXi& vcomp = topology.vertex_components();
    const Eigen::VectorXi& fcomp = topology.face_components();
    r.G = Eigen::VectorXd::Constant(mesh.V.rows(), std::numeric_limits<double>::infinity());
    r.U = r.G;
    for (int c = 0; c < components; ++c) {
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
        // The user's root for its component; root detection (paper Sec. 3) for the others.
        int part_root = -1;
        geometry::RootDetection detection;
        if (user_root >= 0 && vcomp[user_root] == c) {
            part_root = components == 1 ? user_root : to_part[user_root];
        } else {
            detection = geometry::detect_root(part);
            r.timings.contraction += detection.timings.contraction_ms;
            r.timings.sphere_test += detection.timings.sphere_test_ms;
            r.timings.root_curvature += detection.timings.curvature_ms;
            if (detection.root_vertex >= 0) {
                part_root = detection.root_vertex;
            } else if (components > 1) {
                // A blob without end-points (e.g. an octopus' eye): start U at its extremity,
                // the vertex farthest from its centroid.
                Eigen::Index far = 0;
                (part.V.rowwise() - part.V.colwise().mean()).rowwise().squaredNorm().maxCoeff(&far);
                part_root = static_cast<int>(far);
                r.fallback_roots.push_back(to_mesh[static_cast<size_t>(far)]);
            } else {
                throw geometry::Error("root detection found no end-point: give --root VERTEX");
            }
        }
        auto to_global = [&](int v) {
            return components == 1 ? v : to_mesh[static_cast<size_t>(v)];
        };
        for (const geometry::Endpoint& e : detection.endpoints) {
            r.endpoints.push_back(to_global(e.vertex));
        }
        const geometry::UResult u = geometry::compute_u(part, part_root, request.options);
        for (Eigen::Index v = 0; v < part.V.rows(); ++v) {
            const Eigen::Index dst = to_global(static_cast<int>(v));
            r.G[dst] = u.G[v];
            r.U[dst] = u.U[v];
        }
        r.roots.push_back(to_global(part_root));
        r.timings.geodesic += u.timings.geodesic;
        r.timings.curvature += u.timings.curvature;
        r.timings.field += u.timings.field;
        r.timings.poisson += u.timings.poisson;
        const auto tf = Clock::now();
        const geometry::UFeatures features = geometry::extract_u_features(part, u.U);
        for (int v : features.endpoints) {
            r.feature_endpoints.push_back(to_global(v));
        }
        for (int v : features.branch_points) {
            r.branch_points.push_back(to_global(v));
        }
        r.timings.features += ms_since(tf);
    }
    r.feature.assign(static_cast<size_t>(mesh.V.rows()),
                     static_cast<std::uint8_t>(geometry::Feature::none));
    for (int v : r.feature_endpoints) {
        r.feature[v] = static_cast<std::uint8_t>(geometry::Feature::end_point);
    }
    for (int v : r.branch_points) {
        r.feature[v] = static_cast<std::uint8_t>(geometry::Feature::branch_point);
    }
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
    json endpoints = json::array();
    for (int v : r.endpoints) {
        endpoints.push_back({{"vertex", v}, {"position", position(v)}});
    }
    report["endpoints"] = endpoints;
    report["features"] = {{"endpoints", r.feature_endpoints}, {"branch_points", r.branch_points}};
    if (r.roots.size() > 1) {
        json roots = json::array();
        for (int v : r.roots) {
            roots.push_back({{"vertex", v}, {"position", position(v)}});
        }
        report["component_roots"] = roots;           // one per component (extension)
        report["fallback_roots"] = r.fallback_roots; // components without detected end-points
    }
    report["timings_ms"] = {{"load", r.timings.load},
                            {"geodesic", r.timings.geodesic},
                            {"curvature", r.timings.curvature},
                            {"field", r.timings.field},
                            {"poisson", r.timings.poisson},
                            {"contraction", r.timings.contraction},
                            {"sphere_test", r.timings.sphere_test},
                            {"root_curvature", r.timings.root_curvature},
                            {"features", r.timings.features},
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
