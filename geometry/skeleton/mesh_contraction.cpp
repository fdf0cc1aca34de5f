#include "geometry/skeleton/mesh_contraction.h"

#include "geometry/error.h"
#include "geometry/geodesic/shared_pattern_ldlt.h"
#include "geometry/operators/cotan_laplacian.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace ramus::geometry {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// One-ring area per vertex (sum of incident face areas) and the total face area.
double one_ring_areas(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, Eigen::VectorXd& ring) {
    ring.setZero(V.rows());
    double total = 0.0;
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        const Eigen::Vector3d a = V.row(F(f, 0));
        const Eigen::Vector3d b = V.row(F(f, 1));
        const Eigen::Vector3d c = V.row(F(f, 2));
        const double area = 0.5 * (b - a).cross(c - a).norm();
        total += area;
        for (int k = 0; k < 3; ++k) {
            ring[F(f, k)] += area;
        }
    }
    return total;
}

void validate(const Mesh& mesh, const ContractionOptions& o) {
    if (mesh.V.rows() == 0 || mesh.F.rows() == 0) {
        throw InvalidInput("contraction: mesh has no vertices or no triangles");
    }
    if (!mesh.V.allFinite()) {
        throw InvalidInput("contraction: non-finite vertex coordinates");
    }
    if (!(o.initial_laplace_weight > 0.0) || !(o.laplace_weight_growth >= 1.0) ||
        !(o.max_laplace_weight >= o.initial_laplace_weight) || !(o.attraction_weight > 0.0) ||
        !(o.max_attraction_weight >= o.attraction_weight) || !(o.area_ratio_stop >= 0.0) ||
        !(o.min_area_decrease >= 0.0 && o.min_area_decrease < 1.0) || o.max_iterations < 1 ||
        o.stall_patience < 0 || o.max_iterations > 1000 || !(o.max_cotan_weight > 0.0) ||
        !(o.min_cotan_weight <= o.max_cotan_weight)) {
        throw InvalidInput("contraction: invalid options");
    }
}

} // namespace

ContractionResult contract_mesh(const Mesh& mesh, const ContractionOptions& options) {
    validate(mesh, options);
    ContractionResult result;
    const auto t_setup = Clock::now();
    const Eigen::Index n = mesh.V.rows();
    const Eigen::MatrixX3i& F = mesh.F;

    CotanLaplacianAssembler assembler(F, n); // throws InvalidInput on bad indices
    // L with our own values (clamped cotangent weights, Au et al.'s scale: ω = cot α + cot β).
    Eigen::SparseMatrix<double> L = assembler.matrix();
    const int* L_outer = L.outerIndexPtr();
    const int* L_inner = L.innerIndexPtr();

    // Pattern of N: that of L (implicit flow) or of LᵀL = L² (L symmetric), both triangles
    // stored, compressed; the diagonal is always stored because L's is.
    const bool least_squares = options.system == ContractionSystem::least_squares;
    Eigen::SparseMatrix<double> N;
    if (!least_squares) {
        N = L;
    } else {
        Eigen::SparseMatrix<double> ones = L;
        std::fill(ones.valuePtr(), ones.valuePtr() + ones.nonZeros(), 1.0);
        N = ones * ones;
    }
    N.makeCompressed();
    const int* N_outer = N.outerIndexPtr();
    const int* N_inner = N.innerIndexPtr();
    std::vector<int> N_diagonal(static_cast<size_t>(n));
    for (Eigen::Index k = 0; k < n; ++k) {
        for (int s = N_outer[k]; s < N_outer[k + 1]; ++s) {
            if (N_inner[s] == k) {
                N_diagonal[k] = s;
            }
        }
    }
    std::vector<double> N_values(static_cast<size_t>(N.nonZeros()));
    // One ordering for every iteration (the pattern never changes): AMD, or nested dissection
    // with CHOLMOD's supernodal factorization on fill-heavy (grid-like) meshes, where Eigen's
    // simplicial factor of a 500k-vertex grid took ~25 s per iteration.
    const auto ordering =
        std::make_shared<const SharedPatternOrdering>(N, LdltBackend::automatic, &mesh.V);
    SharedPatternLdlt ldlt(ordering);

    Eigen::VectorXd ring0;
    const double area0 = one_ring_areas(mesh.V, F, ring0);
    if (!(area0 > 0.0)) {
        throw InvalidInput("contraction: mesh has zero area");
    }
    Eigen::Vector3d box0 = mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff();
    result.setup_ms = ms_since(t_setup);

    const auto t_iter = Clock::now();
    Eigen::MatrixX3d P = mesh.V;
    Eigen::VectorXd ring = ring0;
    Eigen::VectorXd acc = Eigen::VectorXd::Zero(n); // dense accumulator for one column of N
    Eigen::MatrixX3d rhs(n, 3);
    Eigen::VectorXd wh2(n);
    double wl = options.initial_laplace_weight;
    Eigen::MatrixX3d best = P;
    double best_ratio = 1.0;
    int stalled = 0;
    for (int iter = 0; iter < options.max_iterations; ++iter) {
        // L on the current positions, cotangent weights clamped, diagonal = −(column sum).
        assembler.assemble_values(P, L.valuePtr());
        double* Lv = L.valuePtr();
        for (Eigen::Index j = 0; j < n; ++j) {
            double sum = 0.0;
            int diag = -1;
            for (int s = L_outer[j]; s < L_outer[j + 1]; ++s) {
                if (L_inner[s] == j) {
                    diag = s;
                    continue;
                }
                const double w =
                    std::clamp(2.0 * Lv[s], options.min_cotan_weight, options.max_cotan_weight);
                Lv[s] = w;
                sum += w;
            }
            if (diag >= 0) {
                Lv[diag] = -sum;
            }
        }
        // W_H from the one-ring area ratio.
        for (Eigen::Index i = 0; i < n; ++i) {
            double w = options.attraction_weight;
            if (ring0[i] > 0.0) {
                w = ring[i] > 0.0 ? options.attraction_weight * std::sqrt(ring0[i] / ring[i])
                                  : options.max_attraction_weight;
            }
            w = std::min(w, options.max_attraction_weight);
            wh2[i] = w * w;
        }
        // N = W_L²·L² + W_H² (least squares) or W_H² − W_L·L (implicit flow), column by column;
        // for L²: N(:,k) = Σ_{j ∈ col k} L(j,k)·L(:,j).
        const double wl2 = wl * wl;
        if (!least_squares) {
            for (Eigen::Index s = 0; s < L.nonZeros(); ++s) {
                N_values[s] = -wl * Lv[s]; // N has L's pattern, slot for slot
            }
        }
        for (Eigen::Index k = 0; least_squares && k < n; ++k) {
            for (int s = L_outer[k]; s < L_outer[k + 1]; ++s) {
                const int j = L_inner[s];
                const double ljk = Lv[s];
                for (int t = L_outer[j]; t < L_outer[j + 1]; ++t) {
                    acc[L_inner[t]] += ljk * Lv[t];
                }
            }
            for (int s = N_outer[k]; s < N_outer[k + 1]; ++s) {
                N_values[s] = wl2 * acc[N_inner[s]];
                acc[N_inner[s]] = 0.0;
            }
        }
        for (Eigen::Index k = 0; k < n; ++k) {
            N_values[N_diagonal[k]] += wh2[k];
        }
        const auto t_fact = Clock::now();
        try {
            ldlt.factorize(N_values.data());
        } catch (const SolverError& e) {
            throw SolverError("contraction: factorization failed at iteration " +
                              std::to_string(iter + 1) + " (" + e.what() + ")");
        }
        result.factorize_ms += ms_since(t_fact);
        rhs = wh2.asDiagonal() * P;
        // The three coordinates share the one factor.
        Eigen::MatrixX3d next;
        ldlt.solve(rhs, next);
        if (!next.allFinite()) {
            throw SolverError("contraction: non-finite positions at iteration " +
                              std::to_string(iter + 1));
        }
        const Eigen::Vector3d box = next.colwise().maxCoeff() - next.colwise().minCoeff();
        if ((box.array() > 1.2 * box0.array() + 1e-12).any()) {
            break; // diverging: keep the best positions so far
        }
        Eigen::VectorXd next_ring;
        const double area = one_ring_areas(next, F, next_ring);
        const double ratio = area / area0;
        const bool improved = ratio <= (1.0 - options.min_area_decrease) * best_ratio;
        P = std::move(next);
        ring = std::move(next_ring);
        result.area_ratio.push_back(ratio);
        result.iterations = iter + 1;
        if (improved) {
            best_ratio = ratio;
            best = P;
            result.best_iteration = iter + 1;
            stalled = 0;
        } else if (++stalled > options.stall_patience) {
            break; // contraction has stalled: the best positions are kept
        }
        if (ratio < options.area_ratio_stop) {
            break;
        }
        wl = std::min(wl * options.laplace_weight_growth, options.max_laplace_weight);
    }
    result.iterate_ms = ms_since(t_iter);
    result.positions = std::move(best);
    return result;
}

} // namespace ramus::geometry
