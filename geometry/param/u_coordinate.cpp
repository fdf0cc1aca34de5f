#include "geometry/param/u_coordinate.h"

#include "geometry/curvature/curvature.h"
#include "geometry/error.h"
#include "geometry/mesh/topology.h"
#include "geometry/operators/gradient.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace ramus::geometry {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

} // namespace

UCoordinateSolver::~UCoordinateSolver() = default;

UCoordinateSolver::UCoordinateSolver(const Mesh& mesh, const UOptions& options)
    : V_(mesh.V), options_(options) {
    if (options.smoothing_iterations < 0 || options.smoothing_iterations > 100000) {
        throw InvalidInput("field smoothing iterations must be in [0, 100000]");
    }
    if (mesh.F.rows() == 0 || mesh.V.rows() == 0) {
        throw InvalidInput("mesh has no triangles");
    }
    if (mesh.F.minCoeff() < 0 || mesh.F.maxCoeff() >= mesh.V.rows()) {
        throw InvalidInput("triangle vertex index out of range");
    }
    if (!mesh.V.allFinite()) {
        throw InvalidInput("mesh has non-finite vertex coordinates");
    }
    diagonal_ = (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).norm();
    // Curvature does not depend on the source: estimate it while the factorizations run.
    std::exception_ptr curvature_error;
    auto curvature_job = [&] {
        try {
            const auto t0 = Clock::now();
            const Curvature k = compute_curvature(mesh.V, mesh.F);
            C_ = face_min_curvature_direction(mesh.V, mesh.F, k, &anisotropy_);
            vertex_normals_ = k.normals;
            mean_curvature_ = k.mean;
            principal_curvature_ = k.k_min.cwiseAbs().cwiseMax(k.k_max.cwiseAbs());
            setup_.curvature = ms_since(t0);
        } catch (...) {
            curvature_error = std::current_exception();
        }
    };
    const auto t0 = Clock::now();
    std::thread worker;
    if (options.parallel) {
        worker = std::thread(curvature_job);
    }
    try {
        HeatGeodesicOptions heat_options = options.heat;
        heat_options.parallel = heat_options.parallel && options.parallel;
        heat_ = std::make_unique<HeatGeodesicSolver>(mesh.V, mesh.F, heat_options);
    } catch (...) {
        if (worker.joinable()) {
            worker.join();
        }
        throw;
    }
    setup_.geodesic = ms_since(t0);
    if (worker.joinable()) {
        worker.join();
    } else {
        curvature_job();
    }
    if (curvature_error) {
        std::rethrow_exception(curvature_error);
    }
    // A clipped vessel end's rim has only one-sided curvature estimates: C there is noise (it
    // gave aorta_bifurcation_open a minimum on an outlet rim), so ∇G takes over (orient_field) —
    // except on the loop through the source, where ∇G runs along the rim (solve()).
    rim_loop_.assign(static_cast<size_t>(mesh.F.rows()), -1);
    if (heat_->has_boundary()) {
        std::optional<Topology> own;
        if (!options.boundary_loops) {
            own.emplace(mesh.F, mesh.V.rows());
        }
        vertex_loop_.assign(static_cast<size_t>(mesh.V.rows()), -1);
        const auto& loops = own ? own->boundary_loops() : *options.boundary_loops;
        for (size_t l = 0; l < loops.size(); ++l) {
            for (const int v : loops[l]) {
                if (v < 0 || v >= mesh.V.rows()) {
                    throw InvalidInput("boundary loop vertex " + std::to_string(v) +
                                       " out of range");
                }
                vertex_loop_[static_cast<size_t>(v)] = static_cast<int>(l);
            }
        }
        for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
            for (int k = 0; k < 3; ++k) {
                const int loop = vertex_loop_[static_cast<size_t>(mesh.F(f, k))];
                if (loop >= 0) {
                    rim_loop_[static_cast<size_t>(f)] = loop;
                }
            }
        }
    }
    setup_.total = ms_since(t0);
}

double UCoordinateSolver::source_zone_radius(const Eigen::VectorXd& G, int source) const {
    const double near = kSourceZoneEdges * heat_->mean_edge_length();
    if (heat_->boundary_vertices()[static_cast<size_t>(source)]) {
        return near; // on a clipped end's rim: the rim is the cross-section through the source
    }
    double max_g = 0.0;
    for (Eigen::Index v = 0; v < G.size(); ++v) {
        if (std::isfinite(G[v])) {
            max_g = std::max(max_g, G[v]);
        }
    }
    // The vessel radius 1/κ: the median over the curved vertices near the source (a flat cap's
    // disc says nothing: kPlanarCurvature), widening the neighbourhood until a quarter of it is
    // curved (as u_features does).
    const double flat = kPlanarCurvature / diagonal_;
    std::vector<double> k;
    for (double reach = near; reach <= 16.0 * near; reach *= 2.0) {
        k.clear();
        long count = 0;
        for (Eigen::Index v = 0; v < G.size(); ++v) {
            if (G[v] <= reach) {
                ++count;
                if (principal_curvature_[v] > flat) {
                    k.push_back(principal_curvature_[v]);
                }
            }
        }
        if (4 * static_cast<long>(k.size()) >= count && !k.empty()) {
            break;
        }
    }
    if (k.empty()) {
        return std::max(near, kSourceZoneMaxFraction * max_g);
    }
    std::nth_element(k.begin(), k.begin() + std::ptrdiff_t(k.size() / 2), k.end());
    const double radius = kSourceZoneRadii / k[k.size() / 2];
    return std::max(near, std::min(radius, kSourceZoneMaxFraction * max_g));
}

double UCoordinateSolver::local_vessel_radius(int v, double max_g) const {
    // 1/κ from the median principal curvature over v's one-ring (curved vertices only).
    const double flat = kPlanarCurvature / diagonal_;
    std::vector<double> k;
    const Eigen::SparseMatrix<double>& adjacency = heat_->laplacian();
    for (Eigen::SparseMatrix<double>::InnerIterator it(adjacency, v); it; ++it) {
        if (principal_curvature_[it.row()] > flat) {
            k.push_back(principal_curvature_[it.row()]);
        }
    }
    const double near = kSourceZoneEdges * heat_->mean_edge_length();
    if (k.empty()) {
        return near;
    }
    std::nth_element(k.begin(), k.begin() + std::ptrdiff_t(k.size() / 2), k.end());
    return std::clamp(1.0 / k[k.size() / 2], near, std::max(near, kSourceZoneMaxFraction * max_g));
}

UResult UCoordinateSolver::solve(int source) const {
    return solve(std::vector<int>{source});
}

UResult UCoordinateSolver::solve(const std::vector<int>& sources) const {
    const auto t_start = Clock::now();
    if (sources.empty()) {
        throw InvalidInput("U needs at least one source vertex");
    }
    UResult r;
    const int source = sources.front();
    r.source = source;
    const bool set = sources.size() > 1;
    if (set) {
        r.source_set = sources;
    }
    const Eigen::MatrixX3i& F = heat_->faces();
    const Eigen::Index n = V_.rows();

    auto t0 = Clock::now();
    r.G = set ? heat_->distance(sources, true) : heat_->distance(source); // validates the sources
    r.timings.geodesic = ms_since(t0);

    t0 = Clock::now();
    Eigen::MatrixX3d gradG = face_gradient_from_basis(heat_->gradient_basis(), F, r.G);
    for (Eigen::Index f = 0; f < gradG.rows(); ++f) {
        if (!gradG.row(f).allFinite()) {
            gradG.row(f).setZero(); // faces of other components
        }
    }
    // Rim faces (clipped ends) trust ∇G, but not on the loop through a source vertex, where ∇G
    // runs along the rim (constructor). A source set (a whole loop) sends ∇G across its rim.
    const int source_loop =
        vertex_loop_.empty() || set ? -1 : vertex_loop_[static_cast<size_t>(source)];
    Eigen::VectorXd rim_anisotropy;
    if (!vertex_loop_.empty()) {
        rim_anisotropy = anisotropy_;
        for (Eigen::Index f = 0; f < F.rows(); ++f) {
            const int loop = rim_loop_[static_cast<size_t>(f)];
            if (loop >= 0 && loop != source_loop) {
                rim_anisotropy[f] = 0.0;
            }
        }
    }
    const Eigen::VectorXd* anisotropy = !options_.isotropic_blend ? nullptr
                                        : vertex_loop_.empty()    ? &anisotropy_
                                                                  : &rim_anisotropy;
    const int threads = options_.parallel ? 2 : 1;
    const Eigen::MatrixX3d Z0 = orient_field(C_, gradG, anisotropy, threads);
    r.Z = smooth_field(V_, F, Z0, heat_->laplacian(), vertex_normals_, heat_->face_areas(),
                       options_.smoothing_iterations, threads);
    if (options_.isotropic_blend) {
        // direction_field.h: the smoothing's sign choices and the source, decided again.
        r.Z = orient_field(r.Z, gradG, anisotropy, threads);
        // A set is a vessel end's cross-section (a rim or a cap): only the smoothing's reach.
        steer_to_source(r.Z, gradG, F, r.G,
                        set ? kSourceZoneEdges * heat_->mean_edge_length()
                            : source_zone_radius(r.G, source),
                        threads);
    }
    r.timings.field = ms_since(t0);

    t0 = Clock::now();
    // Eq. (2) on the faces of the source's component: the others carry no field (their U is
    // +inf below).
    std::vector<char> active(static_cast<size_t>(F.rows()));
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        active[static_cast<size_t>(f)] = std::isfinite(r.G[F(f, 0)]) ? 1 : 0;
    }
    // A set is U's zero (Dirichlet); a vertex source fixes the constant.
    const std::vector<int> zero_set = set ? sources : std::vector<int>{};
    r.U = heat_->solve_potential(r.Z, active, zero_set);
    double max_g = 0.0;
    for (Eigen::Index v = 0; v < n; ++v) {
        if (std::isfinite(r.G[v])) {
            max_g = std::max(max_g, r.G[v]);
        }
    }
    if (options_.isotropic_blend) {
        // direction_field.h: the minima the steps above leave, repaired where they are (Z is
        // still the oriented, smoothed field elsewhere; the factorization is reused).
        const Eigen::SparseMatrix<double>& adjacency = heat_->laplacian();
        // Repairs the minima of U (Z's potential) in place; returns how many are left.
        const auto repair = [&](Eigen::MatrixX3d& Z, Eigen::VectorXd& U, bool on_intrinsic,
                                std::vector<int> minima) {
            for (int round = 0; round < kMinimumRepairRounds && !minima.empty(); ++round) {
                std::vector<double> radii;
                for (const int m : minima) {
                    radii.push_back(std::ldexp(local_vessel_radius(m, max_g), round));
                }
                steer_near_vertices(Z, gradG, V_, F, adjacency, minima, radii);
                U = heat_->solve_potential(Z, active, zero_set, on_intrinsic);
                minima = spurious_minima(adjacency, U, sources);
            }
            return minima.size();
        };
        if (std::vector<int> minima = spurious_minima(adjacency, r.U, sources); !minima.empty()) {
            Eigen::MatrixX3d Z = r.Z; // the field before the repair
            const size_t left = repair(r.Z, r.U, false, std::move(minima));
            if (left > 0 && heat_->has_intrinsic_potential()) {
                // A minimum that Z = ∇G/|∇G| around it does not remove sits where the input
                // mesh's cotan weights are negative (no discrete maximum principle; octopus):
                // the same Eq. (2) on the intrinsic Delaunay triangulation, from the field
                // before the repair, kept where it leaves fewer minima.
                Eigen::VectorXd U = heat_->solve_potential(Z, active, zero_set, true);
                if (repair(Z, U, true, spurious_minima(adjacency, U, sources)) < left) {
                    r.Z = std::move(Z);
                    r.U = std::move(U);
                }
            }
        }
    }
    const double u0 = r.U[source];
    double max_u = -std::numeric_limits<double>::infinity();
    for (Eigen::Index v = 0; v < n; ++v) {
        if (std::isfinite(r.G[v])) {
            r.U[v] -= u0;
            max_u = std::max(max_u, r.U[v]);
        }
    }
    if (!(max_u > 0.0) || !std::isfinite(max_u)) {
        throw SolverError("U is constant: the field Z has no potential growing from the source");
    }
    const double scale = max_g / max_u;
    for (Eigen::Index v = 0; v < n; ++v) {
        r.U[v] = std::isfinite(r.G[v]) ? r.U[v] * scale : std::numeric_limits<double>::infinity();
    }
    r.timings.poisson = ms_since(t0);
    r.timings.total = ms_since(t_start);
    return r;
}

UResult compute_u(const Mesh& mesh, int source, const UOptions& options) {
    const auto t0 = Clock::now();
    if (mesh.V.rows() > 0 && (source < 0 || source >= mesh.V.rows())) {
        throw InvalidInput("source vertex " + std::to_string(source) + " out of range (mesh has " +
                           std::to_string(mesh.V.rows()) + " vertices)");
    }
    const UCoordinateSolver solver(mesh, options);
    UResult r = solver.solve(source);
    r.C = solver.min_curvature_directions();
    r.timings.geodesic += solver.setup_timings().geodesic;
    r.timings.curvature += solver.setup_timings().curvature;
    r.timings.total = ms_since(t0);
    return r;
}

} // namespace ramus::geometry
