#include "geometry/geodesic/heat_geodesic.h"

#include "geometry/error.h"
#include "geometry/operators/divergence.h"
#include "geometry/operators/gradient.h"
#include "geometry/operators/mass_matrix.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <numeric>
#include <string>
#include <thread>

namespace ramus::geometry {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Connected components of the vertex graph of F (union-find with path halving).
std::vector<int> vertex_components(const Eigen::MatrixX3i& F, Eigen::Index n) {
    std::vector<int> parent(static_cast<size_t>(n));
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int x) {
        while (parent[x] != x) {
            parent[x] = parent[parent[x]];
            x = parent[x];
        }
        return x;
    };
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        const int a = find(F(f, 0));
        for (int k = 1; k < 3; ++k) {
            const int b = find(F(f, k));
            if (a != b) {
                parent[b] = a;
            }
        }
    }
    for (Eigen::Index v = 0; v < n; ++v) {
        parent[v] = find(static_cast<int>(v));
    }
    return parent;
}

} // namespace

HeatGeodesicSolver::~HeatGeodesicSolver() = default;
HeatGeodesicSolver::HeatGeodesicSolver(HeatGeodesicSolver&&) noexcept = default;
HeatGeodesicSolver& HeatGeodesicSolver::operator=(HeatGeodesicSolver&&) noexcept = default;

HeatGeodesicSolver::HeatGeodesicSolver(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                       const HeatGeodesicOptions& options)
    : F_(F), options_(options) {
    const Eigen::Index n = V.rows();
    if (n == 0 || F.rows() == 0) {
        throw InvalidInput("mesh has no triangles");
    }
    if (!V.allFinite()) {
        throw InvalidInput("mesh has non-finite vertex coordinates");
    }
    if (!(options.time_factor > 0.0) || !std::isfinite(options.time_factor)) {
        throw InvalidInput("heat time factor must be positive");
    }
    auto t0 = Clock::now();
    // The assembler (pattern, slots: ~80 B per triangle) is freed before the factorizations,
    // which set the peak memory.
    auto assembler = std::make_unique<CotanLaplacianAssembler>(F, n); // validates indices
    assembler->assemble(V);
    L_ = assembler->matrix();
    const std::vector<int> diag = assembler->diagonal_slots();
    basis_ = geometry::gradient_basis(V, F);
    areas_ = geometry::face_areas(V, F);
    mass_ = Eigen::VectorXd::Zero(n);
    double edge_sum = 0.0;
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            mass_[F(f, k)] += areas_[f] / 3.0;
            edge_sum += (V.row(F(f, k)) - V.row(F(f, (k + 1) % 3))).norm();
        }
    }
    h_ = edge_sum / (3.0 * static_cast<double>(F.rows()));
    if (!(h_ > 0.0)) {
        throw InvalidInput("mesh has zero mean edge length");
    }
    Eigen::Index unreferenced = 0;
    for (Eigen::Index v = 0; v < n; ++v) {
        unreferenced += mass_[v] > 0.0 ? 0 : 1;
    }
    if (unreferenced > 0) {
        throw InvalidInput("mesh has " + std::to_string(unreferenced) +
                           " vertices in no triangle (or only in point-like ones)");
    }
    t_ = options.time_factor * h_ * h_;
    // Boundary edges: undirected edges (canonical slot: row < column) used by one face only.
    {
        std::vector<unsigned char> uses(static_cast<size_t>(L_.nonZeros()), 0);
        const std::vector<int>& slots = assembler->edge_slots();
        auto canonical = [&](Eigen::Index f, int k) {
            const int i = F(f, (k + 1) % 3), j = F(f, (k + 2) % 3);
            return i < j ? slots[6 * f + 2 * k] : slots[6 * f + 2 * k + 1];
        };
        for (Eigen::Index f = 0; f < F.rows(); ++f) {
            for (int k = 0; k < 3; ++k) {
                unsigned char& u = uses[canonical(f, k)];
                u = static_cast<unsigned char>(std::min(u + 1, 2));
            }
        }
        boundary_.assign(static_cast<size_t>(n), 0);
        for (Eigen::Index f = 0; f < F.rows(); ++f) {
            for (int k = 0; k < 3; ++k) {
                if (uses[canonical(f, k)] == 1) {
                    boundary_[F(f, (k + 1) % 3)] = 1;
                    boundary_[F(f, (k + 2) % 3)] = 1;
                }
            }
        }
        boundary_count_ = std::count(boundary_.begin(), boundary_.end(), 1);
    }
    assembler.reset();
    components_ = vertex_components(F, n);
    timings_.operators = ms_since(t0);

    t0 = Clock::now();
    auto ordering =
        std::make_shared<const SharedPatternOrdering>(L_, options.backend, &V, options.ordering);
    timings_.ordering = ms_since(t0);
    timings_.backend = ordering->backend();
    timings_.factor_nonzeros = ordering->factor_nonzeros();
    timings_.nested_dissection = ordering->nested_dissection();

    t0 = Clock::now();
    const Eigen::Index nnz = L_.nonZeros();
    const double* Lv = L_.valuePtr();
    const bool want_neumann = options.boundary != HeatBoundary::dirichlet || !has_boundary();
    const bool want_dirichlet = options.boundary != HeatBoundary::neumann && has_boundary();
    // Poisson −L + εM: on its own thread (or first) while the heat matrices factorize here.
    const double eps = 1e-10 / t_;
    auto factor_poisson = [&] {
        std::vector<double> values(static_cast<size_t>(nnz));
        for (Eigen::Index k = 0; k < nnz; ++k) {
            values[k] = -Lv[k];
        }
        for (Eigen::Index v = 0; v < n; ++v) {
            values[diag[v]] += eps * mass_[v];
        }
        poisson_ = std::make_unique<SharedPatternLdlt>(ordering);
        poisson_->factorize(values.data());
    };
    std::exception_ptr poisson_error;
    std::thread poisson_thread;
    if (options.parallel) {
        poisson_thread = std::thread([&] {
            try {
                factor_poisson();
            } catch (...) {
                poisson_error = std::current_exception();
            }
        });
    } else {
        factor_poisson();
    }
    try {
        std::vector<double> values(static_cast<size_t>(nnz));
        // Heat step M − tL.
        for (Eigen::Index k = 0; k < nnz; ++k) {
            values[k] = -t_ * Lv[k];
        }
        for (Eigen::Index v = 0; v < n; ++v) {
            values[diag[v]] += mass_[v];
        }
        if (want_neumann || options.boundary == HeatBoundary::average) {
            heat_neumann_ = std::make_unique<SharedPatternLdlt>(ordering);
            heat_neumann_->factorize(values.data());
        }
        if (want_dirichlet) {
            // u = 0 on boundary vertices: their rows and columns become identity-like (diagonal
            // kept), which keeps the pattern and the symmetry.
            const int* outer = L_.outerIndexPtr();
            const int* inner = L_.innerIndexPtr();
            for (Eigen::Index j = 0; j < n; ++j) {
                for (int k = outer[j]; k < outer[j + 1]; ++k) {
                    const int i = inner[k];
                    if (i != j && (boundary_[i] || boundary_[j])) {
                        values[k] = 0.0;
                    }
                }
            }
            heat_dirichlet_ = std::make_unique<SharedPatternLdlt>(ordering);
            heat_dirichlet_->factorize(values.data());
        }
    } catch (...) {
        if (poisson_thread.joinable()) {
            poisson_thread.join();
        }
        throw;
    }
    if (poisson_thread.joinable()) {
        poisson_thread.join();
    }
    if (poisson_error) {
        std::rethrow_exception(poisson_error);
    }
    timings_.factorize = ms_since(t0);
}

Eigen::VectorXd HeatGeodesicSolver::heat(const std::vector<int>& sources) const {
    const Eigen::Index n = vertex_count();
    Eigen::VectorXd delta = Eigen::VectorXd::Zero(n);
    bool source_on_boundary = false;
    for (int s : sources) {
        delta[s] = 1.0;
        source_on_boundary = source_on_boundary || boundary_[s];
    }
    const bool use_dirichlet = heat_dirichlet_ && !source_on_boundary;
    if (heat_neumann_ && (!use_dirichlet || options_.boundary == HeatBoundary::average)) {
        Eigen::VectorXd u = heat_neumann_->solve(delta);
        if (use_dirichlet) {
            u = 0.5 * (u + heat_dirichlet_->solve(delta));
        }
        return u;
    }
    if (use_dirichlet) {
        return heat_dirichlet_->solve(delta);
    }
    throw SolverError("no heat factorization applies to a source on the boundary with "
                      "Dirichlet-only conditions");
}

Eigen::VectorXd HeatGeodesicSolver::distance(int source) const {
    return distance(std::vector<int>{source});
}

Eigen::VectorXd HeatGeodesicSolver::distance(const std::vector<int>& sources) const {
    const Eigen::Index n = vertex_count();
    if (sources.empty()) {
        throw InvalidInput("heat geodesic needs at least one source vertex");
    }
    for (int s : sources) {
        if (s < 0 || s >= n) {
            throw InvalidInput("source vertex " + std::to_string(s) + " out of range (mesh has " +
                               std::to_string(n) + " vertices)");
        }
    }
    solve_timings_ = {};
    std::vector<char> reliable;
    Eigen::VectorXd G = distance_pass(sources, reliable);
    if (std::all_of(reliable.begin(), reliable.end(), [](char r) { return r != 0; })) {
        return G;
    }
    // The heat did not reach every vertex of the sources' components with usable precision
    // (it decays like exp(−d/√t): at t = h² it underflows ~700 edges from the source; a 1M-
    // triangle tube tree or a long clipped vessel is deeper). Continue from an isoline inside
    // the reached region: distances beyond it are its level plus the distance to the isoline
    // (every path out crosses it), so each pass extends G by most of one pass's reach.
    const int* outer = L_.outerIndexPtr();
    const int* inner = L_.innerIndexPtr();
    const double inf = std::numeric_limits<double>::infinity();
    Eigen::VectorXd result = Eigen::VectorXd::Constant(n, inf);
    std::vector<char> done(static_cast<size_t>(n), 0);
    double offset = 0.0;
    for (int pass = 1;; ++pass) {
        double reach = 0.0;
        bool all_reached = true;
        for (Eigen::Index v = 0; v < n; ++v) {
            if (!done[v]) {
                all_reached = all_reached && reliable[v];
                reach = reliable[v] ? std::max(reach, G[v]) : reach;
            }
        }
        // The last pass takes every remaining vertex (also when a pass reaches no further than a
        // couple of edges: a pocket the heat cannot enter keeps its smooth Poisson value).
        const bool last = all_reached || pass == kMaxDistancePasses || !(reach > 2.0 * h_);
        const double level = last ? inf : kPassAdvance * reach;
        // This pass fixes G inside the isoline G = level (everything, in the last pass). An
        // unreached vertex inside it is a pocket the heat could not enter, not a far one (far
        // ones sit on the plateau beyond the reached distance): it keeps this pass's value.
        std::vector<char> inside(static_cast<size_t>(n), 0);
        for (Eigen::Index v = 0; v < n; ++v) {
            if (!done[v] && std::isfinite(G[v]) && G[v] <= level) {
                result[v] = offset + G[v];
                inside[v] = 1;
            }
        }
        // The next pass starts just outside the isoline: vertices next to one fixed now.
        std::vector<int> front;
        for (Eigen::Index v = 0; v < n && !last; ++v) {
            if (done[v] || inside[v] || !reliable[v] || !std::isfinite(G[v])) {
                continue;
            }
            if (!heat_neumann_ && boundary_[v]) {
                continue; // Dirichlet-only heat cannot start on the boundary
            }
            for (int k = outer[v]; k < outer[v + 1]; ++k) {
                if (inside[inner[k]]) {
                    front.push_back(static_cast<int>(v));
                    break;
                }
            }
        }
        for (Eigen::Index v = 0; v < n; ++v) {
            done[v] = done[v] || inside[v];
        }
        if (last || front.empty()) {
            break;
        }
        offset += level;
        G = distance_pass(front, reliable);
        solve_timings_.passes = pass + 1;
    }
    return result;
}

Eigen::VectorXd HeatGeodesicSolver::distance_pass(const std::vector<int>& sources,
                                                  std::vector<char>& reliable) const {
    const Eigen::Index n = vertex_count();
    auto t0 = Clock::now();
    const Eigen::VectorXd u = heat(sources);
    solve_timings_.heat += ms_since(t0);
    t0 = Clock::now();
    // Heat values this far below the peak carry no usable direction (near double underflow).
    // Negative values (the cotan Laplacian of obtuse triangles is no M-matrix) still point the
    // way out on the meshes measured; only magnitudes near underflow are cut.
    const double floor = kReliableHeat * u.cwiseAbs().maxCoeff();
    reliable.assign(static_cast<size_t>(n), 0);
    for (Eigen::Index v = 0; v < n; ++v) {
        reliable[v] = std::abs(u[v]) > floor ? 1 : 0;
    }
    // X = −∇u/|∇u| and its integrated divergence −Gᵀ·A·X, fused in one pass over the faces.
    Eigen::VectorXd div = Eigen::VectorXd::Zero(n);
    for (Eigen::Index f = 0; f < F_.rows(); ++f) {
        const int a = F_(f, 0), b = F_(f, 1), c = F_(f, 2);
        if (!reliable[a] && !reliable[b] && !reliable[c]) {
            continue; // underflowed (or noise): no direction to normalize
        }
        const Eigen::RowVector3d g0 = basis_.row(3 * f), g1 = basis_.row(3 * f + 1),
                                 g2 = basis_.row(3 * f + 2);
        Eigen::RowVector3d g = u[a] * g0 + u[b] * g1 + u[c] * g2;
        // Scaled first: |g|² of a far face (u ~ 1e-160) would underflow to 0.
        const double scale = g.cwiseAbs().maxCoeff();
        if (!(scale > 0.0) || !std::isfinite(scale)) {
            continue;
        }
        g /= scale;
        const Eigen::RowVector3d x = (-areas_[f] / g.norm()) * g;
        div[a] -= g0.dot(x);
        div[b] -= g1.dot(x);
        div[c] -= g2.dot(x);
    }
    solve_timings_.normalize += ms_since(t0);
    t0 = Clock::now();
    Eigen::VectorXd phi = solve_poisson(div);
    // Other components get +inf; the shift uses the sources' own components.
    const std::vector<int>& comp = components_;
    std::vector<char> reached_comp(static_cast<size_t>(n), 0);
    for (int s : sources) {
        reached_comp[comp[s]] = 1;
    }
    // Each source's component is shifted by its own source value (components are independent).
    Eigen::VectorXd comp_shift =
        Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
    for (int s : sources) {
        comp_shift[comp[s]] = std::min(comp_shift[comp[s]], phi[s]);
    }
    for (Eigen::Index v = 0; v < n; ++v) {
        if (!reached_comp[comp[v]]) {
            phi[v] = std::numeric_limits<double>::infinity();
            reliable[v] = 1; // nothing to reach there
            continue;
        }
        phi[v] -= comp_shift[comp[v]];
        if (!std::isfinite(phi[v])) {
            throw SolverError("heat geodesic produced non-finite distances");
        }
    }
    solve_timings_.poisson += ms_since(t0);
    return phi;
}

Eigen::VectorXd HeatGeodesicSolver::solve_poisson(const Eigen::VectorXd& rhs) const {
    if (rhs.size() != vertex_count()) {
        throw InvalidInput("Poisson right-hand side has the wrong length");
    }
    return poisson_->solve(-rhs);
}

Eigen::VectorXd heat_geodesic(const Mesh& mesh, int source, const HeatGeodesicOptions& options) {
    return HeatGeodesicSolver(mesh.V, mesh.F, options).distance(source);
}

} // namespace ramus::geometry
