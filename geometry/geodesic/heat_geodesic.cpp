#include "geometry/geodesic/heat_geodesic.h"

#include "geometry/error.h"
#include "geometry/operators/divergence.h"
#include "geometry/operators/gradient.h"
#include "geometry/operators/intrinsic_delaunay.h"
#include "geometry/operators/triangle_geometry.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <numbers>
#include <numeric>
#include <optional>
#include <string>
#include <thread>

namespace ramus::geometry {
namespace {

using Clock = std::chrono::steady_clock;
// A vertex set as the Dirichlet caches key it.
std::vector<int> sorted_unique(std::vector<int> v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return v;
}

double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// A numeric factorization of `values` (in the ordering's pattern).
std::unique_ptr<SharedPatternLdlt>
factorized(const std::shared_ptr<const SharedPatternOrdering>& ordering, const double* values) {
    auto factor = std::make_unique<SharedPatternLdlt>(ordering);
    factor->factorize(values);
    return factor;
}

// The same, the values freed before the numeric factorization allocates the factor.
std::unique_ptr<SharedPatternLdlt>
factorized(const std::shared_ptr<const SharedPatternOrdering>& ordering,
           std::vector<double>&& values) {
    auto factor = std::make_unique<SharedPatternLdlt>(ordering);
    factor->factorize(std::move(values));
    return factor;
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
    if (!(options.intrinsic_poisson_fraction >= 0.0)) {
        throw InvalidInput("intrinsic Poisson fraction must be at least 0");
    }
    auto t0 = Clock::now();
    // The assembler (pattern, slots: ~80 B per triangle) is freed before the factorizations,
    // which set the peak memory.
    auto assembler = std::make_unique<CotanLaplacianAssembler>(F, n); // validates indices
    assembler->assemble(V);
    L_ = assembler->matrix();
    const std::vector<int> diag = assembler->diagonal_slots();
    basis_ = CompactGradientBasis(V, F);
    // Areas (as face_areas(), mass_matrix.h), lumped masses and h in one pass over the faces.
    areas_.resize(F.rows());
    mass_ = Eigen::VectorXd::Zero(n);
    double edge_sum = 0.0;
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        const Eigen::Vector3d p[3] = {V.row(F(f, 0)), V.row(F(f, 1)), V.row(F(f, 2))};
        areas_[f] = 0.5 * detail::guarded_double_area(p[0], p[1], p[2]);
        for (int k = 0; k < 3; ++k) {
            mass_[F(f, k)] += areas_[f] / 3.0;
            edge_sum += (p[k] - p[(k + 1) % 3]).norm();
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
    // The heat method's own triangulation (header): only the changed faces and the sparse
    // changes of L and M are kept, in the union pattern.
    std::optional<IntrinsicHeatOperators> intrinsic;
    if (options.intrinsic_delaunay) {
        const auto ti = Clock::now();
        IntrinsicTriangulation T = intrinsic_delaunay(V, F, *assembler);
        timings_.flips = T.flips;
        // t = h² with h the mean edge length of the triangulation the heat runs on (as CGAL's
        // Heat_method_3 on its intrinsic Delaunay triangulation): flips shorten edges.
        const double h_heat = h_ + T.side_length_change / (3.0 * static_cast<double>(F.rows()));
        t_ = options.time_factor * h_heat * h_heat;
        boundary_ = T.boundary; // boundary edges are never flipped: the input's
        if (T.flips > 0) {
            intrinsic = intrinsic_heat_operators(V, F, L_, T);
            face_changed_ = std::move(intrinsic->face_changed);
            intrinsic_faces_ = std::move(intrinsic->faces);
            // What solve_potential needs to carry Z's 1-form through the flips (U on the
            // intrinsic triangulation: intrinsic_potential, or asked per solve).
            for (Eigen::Index f = 0; f < F.rows(); ++f) {
                if (face_changed_[f]) {
                    changed_slots_.push_back(static_cast<int>(f));
                }
            }
            one_form_.input_edges = std::move(T.input_edges);
            one_form_.input_tail = std::move(T.input_tail);
            one_form_.input_head = std::move(T.input_head);
            one_form_.flip_log = std::move(T.flip_log);
            positions_ = V;
        }
        timings_.intrinsic = ms_since(ti);
    } else {
        // Boundary edges: undirected edges (canonical slot: row < column) used by one face only.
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
    }
    boundary_count_ = std::count(boundary_.begin(), boundary_.end(), 1);
    assembler.reset();
    components_ = vertex_components(F, n);
    timings_.operators = ms_since(t0);

    t0 = Clock::now();
    const Eigen::SparseMatrix<double>& pattern = intrinsic ? intrinsic->pattern : L_;
    auto ordering = std::make_shared<const SharedPatternOrdering>(pattern, options.backend, &V,
                                                                  options.ordering);
    timings_.ordering = ms_since(t0);
    timings_.backend = ordering->backend();
    timings_.factor_nonzeros = ordering->factor_nonzeros();
    timings_.nested_dissection = ordering->nested_dissection();

    t0 = Clock::now();
    const Eigen::Index nnz = pattern.nonZeros();
    const std::vector<int>& dg = intrinsic ? intrinsic->diagonal : diag;
    const bool want_neumann = options.boundary != HeatBoundary::dirichlet || !has_boundary();
    const bool want_dirichlet = options.boundary != HeatBoundary::neumann && has_boundary();
    const double eps = 1e-10 / t_;
    // a·L + b·M in `pattern`, with L and M the intrinsic triangulation's (`heat_method`) or the
    // input mesh's.
    auto combine = [&](double a, double b, bool heat_method) {
        std::vector<double> values(static_cast<size_t>(nnz));
        if (intrinsic) {
            intrinsic->scatter(L_, a, values.data());
        } else {
            const double* Lv = L_.valuePtr();
            for (Eigen::Index k = 0; k < nnz; ++k) {
                values[k] = a * Lv[k];
            }
        }
        for (Eigen::Index v = 0; v < n; ++v) {
            values[dg[v]] += b * mass_[v];
        }
        if (intrinsic && heat_method) {
            for (const auto& [slot, d] : intrinsic->laplacian_change) {
                values[slot] += a * d;
            }
            for (const auto& [v, d] : intrinsic->mass_change) {
                values[dg[v]] += b * d;
            }
        }
        return values;
    };
    // M − tL; Dirichlet: u = 0 on boundary vertices, whose rows and columns become
    // identity-like (diagonal kept), which keeps the pattern and the symmetry.
    auto heat_values = [&](bool dirichlet) {
        std::vector<double> values = combine(-t_, 1.0, true);
        if (dirichlet) {
            const int* outer = pattern.outerIndexPtr();
            const int* inner = pattern.innerIndexPtr();
            for (Eigen::Index j = 0; j < n; ++j) {
                for (int k = outer[j]; k < outer[j + 1]; ++k) {
                    const int i = inner[k];
                    if (i != j && (boundary_[i] || boundary_[j])) {
                        values[k] = 0.0;
                    }
                }
            }
        }
        return values;
    };
    // The independent factorizations, taken in turn by up to two threads: U's Poisson matrix
    // (input mesh), the heat step(s), and φ's own Poisson matrix where it is the intrinsic one.
    std::vector<std::function<void()>> jobs;
    // φ's Poisson matrix: the intrinsic one where flips are dense, the input mesh's where they
    // are scattered (kIntrinsicPoissonFraction). U's (solve_potential) is the input mesh's unless
    // intrinsic_potential asks for φ's.
    const bool phi_intrinsic =
        intrinsic && static_cast<double>(intrinsic_faces_.size()) >=
                         options.intrinsic_poisson_fraction * static_cast<double>(F.rows());
    poisson_intrinsic_ = phi_intrinsic && options.intrinsic_potential;
    // U's Poisson values and pattern are kept: a source set's Dirichlet variant is a numeric
    // refactorization on the same ordering (solve_potential).
    ordering_ = ordering;
    auto keep = [&](DirichletVariant& variant, bool intrinsic_values) {
        variant.matrix = pattern;
        const std::vector<double> values = combine(-1.0, eps, intrinsic_values);
        std::copy(values.begin(), values.end(), variant.matrix.valuePtr());
    };
    keep(dirichlet_u_, poisson_intrinsic_);
    if (phi_intrinsic && !poisson_intrinsic_) {
        keep(dirichlet_phi_, true);
    }
    // With a source-set hint the first solve needs only the set's Dirichlet variants: they are
    // factorized here, and U's Neumann matrix when a vertex source first needs it (poisson()).
    const std::vector<int> hint = sorted_unique(options.source_set);
    for (const int v : hint) {
        if (v < 0 || v >= n) {
            throw InvalidInput("source set vertex " + std::to_string(v) + " out of range");
        }
    }
    const bool source_jobs = !options.defer_source_factorizations;
    if (source_jobs && hint.size() > 1) {
        jobs.emplace_back([this, hint] { (void)dirichlet_factor(hint, false); });
    } else if (source_jobs) {
        jobs.emplace_back([this] { (void)poisson(); });
    }
    phi_neumann_ = phi_intrinsic && !poisson_intrinsic_;
    if (phi_neumann_) {
        // As U's above: φ's Neumann matrix serves vertex sources only (with a set hint or
        // deferred, phi_poisson() factorizes it when a vertex source first needs it).
        if (source_jobs && hint.size() > 1) {
            jobs.emplace_back([this, hint] { (void)dirichlet_factor(hint, true); });
        } else if (source_jobs) {
            jobs.emplace_back([this] { (void)phi_poisson(); });
        }
    }
    if (want_neumann || options.boundary == HeatBoundary::average) {
        jobs.emplace_back([&] { heat_neumann_ = factorized(ordering, heat_values(false)); });
    }
    if (want_dirichlet && options.defer_source_factorizations && want_neumann) {
        // The Dirichlet heat step serves sources off the boundary only, and a detected root on a
        // clipped mesh is a boundary loop: heat_dirichlet() factorizes it when a source first
        // needs it (its values kept till then: 8 bytes per pattern entry).
        heat_dirichlet_values_ = heat_values(true);
    } else if (want_dirichlet) {
        jobs.emplace_back([&] { heat_dirichlet_ = factorized(ordering, heat_values(true)); });
    }
    std::atomic<size_t> next{0};
    std::vector<std::exception_ptr> errors(jobs.size());
    auto work = [&] {
        for (size_t j; (j = next.fetch_add(1)) < jobs.size();) {
            try {
                jobs[j]();
            } catch (...) {
                errors[j] = std::current_exception();
            }
        }
    };
    std::thread helper;
    if (options.parallel) {
        helper = std::thread(work);
    }
    work();
    if (helper.joinable()) {
        helper.join();
    }
    for (const std::exception_ptr& e : errors) {
        if (e) {
            std::rethrow_exception(e);
        }
    }
    timings_.factorize = ms_since(t0);
}

const SharedPatternLdlt& HeatGeodesicSolver::heat_dirichlet() const {
    if (!heat_dirichlet_) {
        heat_dirichlet_ = factorized(ordering_, std::move(heat_dirichlet_values_)); // empties it
    }
    return *heat_dirichlet_;
}

Eigen::VectorXd HeatGeodesicSolver::heat(const std::vector<int>& sources, bool continuation) const {
    require_factorizations();
    if (!heat_neumann_ && !heat_dirichlet_) {
        throw SolverError("heat geodesic: the solver served its one solve (its heat "
                          "factorization was released: keep_heat_factorization)");
    }
    const Eigen::Index n = vertex_count();
    Eigen::VectorXd delta = Eigen::VectorXd::Zero(n);
    bool source_on_boundary = false;
    // The same value on every source (a set's heat as with 1 each, scaled): u ≤ ~kHeatPeak,
    // since u_s ≤ δ_s / m_s.
    double smallest_mass = std::numeric_limits<double>::infinity();
    for (int s : sources) {
        smallest_mass = std::min(smallest_mass, mass_[s]);
        source_on_boundary = source_on_boundary || boundary_[s];
    }
    for (int s : sources) {
        delta[s] = kHeatPeak * smallest_mass;
    }
    // A continuation pass starts from an isoline far inside the surface, and its result is used
    // only beyond that isoline: there the boundary conditions matter near the rims it reaches,
    // and Neumann alone (as CGAL's heat method has it everywhere) keeps the Dirichlet heat step
    // from being factorized for it (a clipped tree's root loop never needs it otherwise; at 1.3M
    // triangles that is ~380 MB and ~1 s).
    const bool use_dirichlet = (heat_dirichlet_ || !heat_dirichlet_values_.empty()) &&
                               !source_on_boundary && !(continuation && heat_neumann_);
    if (heat_neumann_ && (!use_dirichlet || options_.boundary == HeatBoundary::average)) {
        Eigen::VectorXd u = heat_neumann_->solve(delta);
        if (use_dirichlet) {
            u = 0.5 * (u + heat_dirichlet().solve(delta));
        }
        return u;
    }
    if (use_dirichlet) {
        return heat_dirichlet().solve(delta);
    }
    throw SolverError("no heat factorization applies to a source on the boundary with "
                      "Dirichlet-only conditions");
}

Eigen::VectorXd HeatGeodesicSolver::distance(int source) const {
    return distance(std::vector<int>{source});
}

Eigen::VectorXd HeatGeodesicSolver::distance(const std::vector<int>& sources,
                                             bool zero_on_sources) const {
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
    const std::vector<int> zero_set =
        zero_on_sources && sources.size() > 1 ? sorted_unique(sources) : std::vector<int>{};
    const double decay_length =
        static_cast<double>(zero_set.size()) * h_ / (2.0 * std::numbers::pi);
    // Other components than the sources' stay at +inf: nothing to reach there.
    std::vector<char> reached_comp(static_cast<size_t>(n), 0);
    for (const int s : sources) {
        reached_comp[static_cast<size_t>(components_[static_cast<size_t>(s)])] = 1;
    }
    std::vector<char> done(static_cast<size_t>(n));
    for (Eigen::Index v = 0; v < n; ++v) {
        done[v] = reached_comp[static_cast<size_t>(components_[v])] ? 0 : 1;
    }
    const int* outer = L_.outerIndexPtr();
    const int* inner = L_.innerIndexPtr();

    // 1. Every heat pass first. The heat decays like exp(−d/√t) and underflows ~1,360 mean edges
    // from its sources (kHeatPeak): log |u| falls linearly with the distance, so its fraction λ
    // of the usable range (peak to kReliableHeat) is that fraction of the pass's reach. Where a
    // pass did not reach every vertex (a subdivided tree, a long clipped vessel), it gives G up
    // to λ = kPassStart, the next pass starts from the vertices just outside that level set, and
    // G blends into the next pass's over kPassStart < λ < kPassAdvance. The sources of every pass
    // come from the heat, not from φ, so a one-use solver frees the heat factorization before
    // φ's Poisson matrix is factorized: the two are never held at once (~380 MB at 1.3M
    // triangles).
    struct Pass {
        std::vector<int> sources;
        Eigen::VectorXd u;
        std::vector<char> fixes;     // the vertices whose G this pass gives
        std::vector<float> handover; // the next pass's weight beyond (0 at kPassStart, 1 past
                                     // kPassAdvance and where the heat did not reach)
    };
    std::vector<Pass> passes;
    std::vector<int> next_sources = sources;
    for (int pass = 0;; ++pass) {
        Pass p;
        p.sources = std::move(next_sources);
        next_sources = {};
        const auto t0 = Clock::now();
        p.u = heat(p.sources, pass > 0);
        solve_timings_.heat += ms_since(t0);
        double peak = 0.0;
        bool all_reached = true;
        for (Eigen::Index v = 0; v < n; ++v) {
            if (!done[v]) {
                const double a = std::abs(p.u[v]);
                peak = std::max(peak, a);
                all_reached = all_reached && a > kReliableHeat;
            }
        }
        bool last = all_reached || pass + 1 == kMaxDistancePasses || !(peak > kReliableHeat);
        const double log_peak = last ? 0.0 : std::log(peak);
        const double log_range = last ? 1.0 : std::log(kReliableHeat) - log_peak;
        const auto fraction = [&](Eigen::Index v) { // λ; 1 where the heat did not reach
            const double a = std::abs(p.u[v]);
            return a > kReliableHeat ? (std::log(a) - log_peak) / log_range : 1.0;
        };
        p.fixes.assign(static_cast<size_t>(n), 0);
        size_t fixed = 0;
        for (Eigen::Index v = 0; v < n; ++v) {
            if (!done[v] && (last || fraction(v) <= kPassStart)) {
                p.fixes[v] = 1;
                ++fixed;
            }
        }
        if (!last) {
            for (Eigen::Index v = 0; v < n; ++v) {
                if (done[v] || p.fixes[v] || !(std::abs(p.u[v]) > kReliableHeat)) {
                    continue;
                }
                if (!heat_neumann_ && boundary_[v]) {
                    continue; // Dirichlet-only heat cannot start on the boundary
                }
                for (int k = outer[v]; k < outer[v + 1]; ++k) {
                    if (p.fixes[inner[k]]) {
                        next_sources.push_back(static_cast<int>(v));
                        break;
                    }
                }
            }
            if (next_sources.empty() || fixed <= p.sources.size()) {
                // A pocket the heat cannot leave, or a pass no further than its own sources:
                // this pass takes every remaining vertex (they keep its smooth Poisson value).
                for (Eigen::Index v = 0; v < n; ++v) {
                    p.fixes[v] = p.fixes[v] || !done[v];
                }
                last = true;
            }
        }
        if (!last) {
            p.handover.assign(static_cast<size_t>(n), 1.0f);
            for (Eigen::Index v = 0; v < n; ++v) {
                if (!done[v] && !p.fixes[v]) {
                    p.handover[v] = static_cast<float>(std::clamp(
                        (fraction(v) - kPassStart) / (kPassAdvance - kPassStart), 0.0, 1.0));
                }
            }
        }
        for (Eigen::Index v = 0; v < n; ++v) {
            done[v] = done[v] || p.fixes[v];
        }
        passes.push_back(std::move(p));
        if (last) {
            break;
        }
    }
    solve_timings_.passes = static_cast<int>(passes.size());
    if (!options_.keep_heat_factorization) {
        // One solve only, and its heat is all computed: φ's Poisson factorization below can
        // reuse the memory.
        heat_neumann_.reset();
        heat_dirichlet_.reset();
        heat_dirichlet_values_ = {};
    }

    // 2. φ of each pass. A continuation's φ is the distance to its sources plus, per connected
    // part of the region left to it (a subtree beyond the level set), the constant that best
    // matches the previous pass's G over the hand-over band (least squares: the mean
    // difference). The level set of u is not quite one of G (G varies along it by a fraction of
    // an edge): the blend over the band spreads that mismatch over ~140 edges.
    const double inf = std::numeric_limits<double>::infinity();
    Eigen::VectorXd result = Eigen::VectorXd::Constant(n, inf);
    Eigen::VectorXd previous;
    std::vector<char> before(static_cast<size_t>(n), 0); // fixed by an earlier pass
    for (size_t k = 0; k < passes.size(); ++k) {
        Pass& p = passes[k];
        // φ of a continuation: on the set's Dirichlet factor once its sources are far from the
        // set (kFarFromZeroSet; the factor is there already, the Neumann one need not be made).
        const std::vector<int>* zero = nullptr;
        if (!zero_set.empty()) {
            double front = k == 0 ? 0.0 : inf;
            for (size_t i = 0; k > 0 && i < p.sources.size(); ++i) {
                front = std::min(front, previous[p.sources[i]]);
            }
            zero = k == 0 || front >= kFarFromZeroSet * decay_length ? &zero_set : nullptr;
        }
        Eigen::VectorXd phi = distance_from_heat(p.u, p.sources, zero);
        p.u = Eigen::VectorXd();
        const std::vector<float>* handover = k > 0 ? &passes[k - 1].handover : nullptr;
        if (handover != nullptr) {
            // The region's parts: labels over the vertex graph of the vertices not fixed yet.
            std::vector<int> part(static_cast<size_t>(n), -1);
            std::vector<int> stack;
            int parts = 0;
            for (Eigen::Index s = 0; s < n; ++s) {
                if (before[s] || part[s] >= 0 ||
                    !reached_comp[static_cast<size_t>(components_[s])]) {
                    continue;
                }
                part[s] = parts;
                stack.assign(1, static_cast<int>(s));
                while (!stack.empty()) {
                    const int v = stack.back();
                    stack.pop_back();
                    for (int e = outer[v]; e < outer[v + 1]; ++e) {
                        const int w = inner[e];
                        if (!before[w] && part[w] < 0) {
                            part[w] = parts;
                            stack.push_back(w);
                        }
                    }
                }
                ++parts;
            }
            // Matched over the band (weight below 1), or failing that on the sources.
            std::vector<double> sum(static_cast<size_t>(parts), 0.0);
            std::vector<long> count(static_cast<size_t>(parts), 0);
            double all_sum = 0.0;
            long all_count = 0;
            for (Eigen::Index v = 0; v < n; ++v) {
                if (part[v] >= 0 && (*handover)[v] < 1.0f) {
                    const double d = previous[v] - phi[v];
                    sum[static_cast<size_t>(part[v])] += d;
                    ++count[static_cast<size_t>(part[v])];
                    all_sum += d;
                    ++all_count;
                }
            }
            if (all_count == 0) {
                for (const int f : p.sources) {
                    all_sum += previous[f] - phi[f];
                    ++all_count;
                }
            }
            const double all_mean = all_sum / static_cast<double>(all_count);
            for (Eigen::Index v = 0; v < n; ++v) {
                if (part[v] >= 0) {
                    const auto c = static_cast<size_t>(part[v]);
                    phi[v] += count[c] > 0 ? sum[c] / static_cast<double>(count[c]) : all_mean;
                }
            }
        }
        for (Eigen::Index v = 0; v < n; ++v) {
            if (p.fixes[v]) {
                const double w = handover != nullptr ? (*handover)[v] : 1.0;
                result[v] = w < 1.0 ? (1.0 - w) * previous[v] + w * phi[v] : phi[v];
                before[v] = 1;
            }
        }
        previous = std::move(phi);
    }
    return result;
}

Eigen::VectorXd HeatGeodesicSolver::distance_from_heat(const Eigen::VectorXd& u,
                                                       const std::vector<int>& sources,
                                                       const std::vector<int>* zero_set) const {
    const Eigen::Index n = vertex_count();
    auto t0 = Clock::now();
    // Heat values this small carry no usable direction (near double underflow).
    // Negative values (the cotan Laplacian of obtuse triangles is no M-matrix) still point the
    // way out on the meshes measured; only magnitudes near underflow are cut.
    std::vector<char> reliable(static_cast<size_t>(n), 0);
    for (Eigen::Index v = 0; v < n; ++v) {
        reliable[v] = std::abs(u[v]) > kReliableHeat ? 1 : 0;
    }
    // X = −∇u/|∇u| and its integrated divergence −Gᵀ·A·X, fused in one pass over the faces;
    // faces a flip changed are replaced by their intrinsic faces below.
    Eigen::VectorXd div = Eigen::VectorXd::Zero(n);
    const bool any_changed = !face_changed_.empty();
    for (Eigen::Index f = 0; f < F_.rows(); ++f) {
        if (any_changed && face_changed_[f]) {
            continue;
        }
        const int a = F_(f, 0), b = F_(f, 1), c = F_(f, 2);
        if (!reliable[a] && !reliable[b] && !reliable[c]) {
            continue; // underflowed (or noise): no direction to normalize
        }
        const Eigen::RowVector3d g1 = basis_(f, 1), g2 = basis_(f, 2), g0 = -(g1 + g2);
        // Scaled first: u near kHeatPeak times a basis gradient (1/h) could overflow, and |g|²
        // of a far face (u ~ 1e-160) would underflow to 0.
        const double scale = std::max({std::abs(u[a]), std::abs(u[b]), std::abs(u[c])});
        if (!(scale > 0.0) || !std::isfinite(scale)) {
            continue;
        }
        // Differences (CompactGradientBasis): a constant has no gradient exactly.
        const Eigen::RowVector3d g = ((u[b] - u[a]) / scale) * g1 + ((u[c] - u[a]) / scale) * g2;
        if (!(g.squaredNorm() > 0.0)) {
            continue;
        }
        const Eigen::RowVector3d x = (-areas_[f] / g.norm()) * g;
        div[a] -= g0.dot(x);
        div[b] -= g1.dot(x);
        div[c] -= g2.dot(x);
    }
    // An intrinsic face has no embedding, only lengths: with the element stiffness S (S_ab =
    // −w_k, w_k = ½ cot θ_k on the edge opposite k) the same −A ∇φ_a·X is (S u)_a / |∇u| and
    // |∇u|² = uᵀSu / A = Σ_edges w (u_i − u_j)² / A.
    for (const IntrinsicFace& face : intrinsic_faces_) {
        const int* v = face.v.data();
        if (!reliable[v[0]] && !reliable[v[1]] && !reliable[v[2]]) {
            continue;
        }
        const double scale = std::max({std::abs(u[v[0]]), std::abs(u[v[1]]), std::abs(u[v[2]])});
        if (!(scale > 0.0) || !std::isfinite(scale) || !(face.area > 0.0)) {
            continue;
        }
        double d[3], energy = 0.0; // d[k]: u difference along the edge opposite corner k
        for (int k = 0; k < 3; ++k) {
            d[k] = (u[v[(k + 1) % 3]] - u[v[(k + 2) % 3]]) / scale;
            energy += face.weight[k] * d[k] * d[k];
        }
        if (!(energy > 0.0)) {
            continue;
        }
        const double inv_norm = std::sqrt(face.area / energy);
        for (int k = 0; k < 3; ++k) {
            const double flux = face.weight[k] * d[k] * inv_norm;
            div[v[(k + 1) % 3]] += flux;
            div[v[(k + 2) % 3]] -= flux;
        }
    }
    solve_timings_.normalize += ms_since(t0);
    t0 = Clock::now();
    Eigen::VectorXd phi;
    if (zero_set != nullptr) {
        // φ = 0 on the whole set (Dirichlet on φ's Poisson matrix): the distance to the set.
        for (const int v : *zero_set) {
            div[v] = 0.0;
        }
        phi = dirichlet_factor(*zero_set, true).solve(-div);
    } else {
        phi = phi_poisson().solve(-div);
    }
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
    return poisson().solve(-rhs);
}

void HeatGeodesicSolver::release_factorizations() {
    heat_neumann_.reset();
    heat_dirichlet_.reset();
    heat_dirichlet_values_ = {};
    poisson_.reset();
    poisson_phi_.reset();
    for (DirichletVariant* variant : {&dirichlet_u_, &dirichlet_phi_}) {
        variant->factor.reset();
        variant->matrix = {};
        variant->set = {};
    }
    ordering_.reset();
}

void HeatGeodesicSolver::require_factorizations() const {
    if (!ordering_) {
        throw SolverError("heat geodesic: the solver served its use (its factorizations were "
                          "released)");
    }
}

const SharedPatternLdlt& HeatGeodesicSolver::poisson() const {
    require_factorizations();
    if (!poisson_) {
        poisson_ = factorized(ordering_, dirichlet_u_.matrix.valuePtr());
    }
    return *poisson_;
}

const SharedPatternLdlt& HeatGeodesicSolver::phi_poisson() const {
    require_factorizations();
    if (!phi_neumann_) {
        return poisson();
    }
    if (!poisson_phi_) {
        poisson_phi_ = factorized(ordering_, dirichlet_phi_.matrix.valuePtr());
    }
    return *poisson_phi_;
}

const SharedPatternLdlt& HeatGeodesicSolver::dirichlet_factor(const std::vector<int>& zero,
                                                              bool phi) const {
    require_factorizations();
    // (Not poisson_phi_: that one may still be factorizing on the other constructor thread.)
    const DirichletVariant& variant =
        phi && dirichlet_phi_.matrix.nonZeros() > 0 ? dirichlet_phi_ : dirichlet_u_;
    if (variant.factor && variant.set == zero) {
        return *variant.factor;
    }
    const Eigen::SparseMatrix<double>& matrix = variant.matrix;
    // The rows and columns of the set become identity-like (diagonal kept): x = 0 there, and the
    // other rows see no coupling to it (their right-hand side needs no correction for a zero).
    std::vector<char> in_set(static_cast<size_t>(vertex_count()), 0);
    for (const int v : zero) {
        in_set[static_cast<size_t>(v)] = 1;
    }
    std::vector<double> values(matrix.valuePtr(), matrix.valuePtr() + matrix.nonZeros());
    const int* outer = matrix.outerIndexPtr();
    const int* inner = matrix.innerIndexPtr();
    for (Eigen::Index j = 0; j < matrix.cols(); ++j) {
        for (int k = outer[j]; k < outer[j + 1]; ++k) {
            const int i = inner[k];
            if (i != j && (in_set[static_cast<size_t>(i)] || in_set[static_cast<size_t>(j)])) {
                values[static_cast<size_t>(k)] = 0.0;
            }
        }
    }
    variant.factor = factorized(ordering_, std::move(values));
    variant.set = zero;
    return *variant.factor;
}

Eigen::VectorXd HeatGeodesicSolver::solve_potential(const Eigen::MatrixX3d& Z,
                                                    const std::vector<char>& active,
                                                    const std::vector<int>& zero,
                                                    bool on_intrinsic) const {
    for (const int v : zero) {
        if (v < 0 || v >= vertex_count()) {
            throw InvalidInput("potential: zero-set vertex " + std::to_string(v) + " out of range");
        }
    }
    const Eigen::Index n = vertex_count();
    if (Z.rows() != F_.rows() || static_cast<Eigen::Index>(active.size()) != F_.rows()) {
        throw InvalidInput("potential: field and face mask must have one row per face");
    }
    // rhs_a = −A ∇φ_a·z per input face = Σ_b w_ab z·(p_b − p_a) (the cotan identity), i.e. the
    // normal equations of min Σ_edges w (U_b − U_a − ω_ab)² with ω_ab = z·(p_b − p_a).
    // On φ's factorizations where asked (U's own are the input mesh's).
    const bool phi_factors = on_intrinsic && !poisson_intrinsic_ && has_intrinsic_potential();
    const bool intrinsic = (poisson_intrinsic_ || phi_factors) && !face_changed_.empty();
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
    for (Eigen::Index f = 0; f < F_.rows(); ++f) {
        if (!active[f] || (intrinsic && face_changed_[f])) {
            continue;
        }
        const Eigen::RowVector3d x = areas_[f] * Z.row(f);
        const Eigen::RowVector3d g1 = basis_(f, 1), g2 = basis_(f, 2);
        rhs[F_(f, 0)] -= (-(g1 + g2)).dot(x);
        rhs[F_(f, 1)] -= g1.dot(x);
        rhs[F_(f, 2)] -= g2.dot(x);
    }
    if (intrinsic) {
        // A flipped face's edges are not input edges: Z's line integrals ω along the input edges
        // (the mean over an edge's active faces of z_f·(p_head − p_tail)) are carried through
        // the flips (transport_one_form), and each intrinsic edge a→b adds w·ω_ab.
        const auto& E = one_form_.input_edges;
        std::vector<double> omega(one_form_.input_tail.size(), 0.0);
        std::vector<int> uses(omega.size(), 0);
        for (Eigen::Index f = 0; f < F_.rows(); ++f) {
            if (!active[f]) {
                continue;
            }
            for (int k = 0; k < 3; ++k) {
                const int e = E(f, k);
                const int tail = one_form_.input_tail[static_cast<size_t>(e)];
                const int head = one_form_.input_head[static_cast<size_t>(e)];
                omega[static_cast<size_t>(e)] +=
                    Z.row(f).dot(positions_.row(head) - positions_.row(tail));
                ++uses[static_cast<size_t>(e)];
            }
        }
        for (size_t e = 0; e < omega.size(); ++e) {
            omega[e] = uses[e] > 0 ? omega[e] / uses[e] : 0.0;
        }
        const EdgeOneForm w = transport_one_form(one_form_, std::move(omega));
        for (size_t i = 0; i < intrinsic_faces_.size(); ++i) {
            const IntrinsicFace& face = intrinsic_faces_[i];
            if (!active[static_cast<size_t>(changed_slots_[i])]) {
                continue;
            }
            for (int k = 0; k < 3; ++k) {
                const int a = face.v[(k + 1) % 3], b = face.v[(k + 2) % 3];
                const double omega_ab = w.along(face.edge[k], a);
                rhs[a] += face.weight[k] * omega_ab;
                rhs[b] -= face.weight[k] * omega_ab;
            }
        }
    }
    if (!zero.empty()) {
        const std::vector<int> set = sorted_unique(zero);
        for (const int v : set) {
            rhs[v] = 0.0;
        }
        return dirichlet_factor(set, phi_factors).solve(-rhs);
    }
    return phi_factors ? phi_poisson().solve(-rhs) : poisson().solve(-rhs);
}

Eigen::VectorXd heat_geodesic(const Mesh& mesh, int source, const HeatGeodesicOptions& options) {
    return HeatGeodesicSolver(mesh.V, mesh.F, options).distance(source);
}

} // namespace ramus::geometry
