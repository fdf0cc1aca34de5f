#include "geometry/geodesic/shared_pattern_ldlt.h"

#include "geometry/error.h"
#include "geometry/geodesic/nested_dissection.h"

#include <algorithm>
#include <amd.h>
#include <array>
#include <thread>
#include <utility>

namespace ramus::geometry {
namespace {

// Below this size a simplicial back-substitution takes less than starting a thread costs.
constexpr Eigen::Index kParallelSolveRows = 20000;

// Each option enum with its names, in the order they are listed in messages.
constexpr std::array<std::pair<LdltBackend, const char*>, 3> kBackendNames{{
    {LdltBackend::automatic, "automatic"},
    {LdltBackend::simplicial, "simplicial"},
    {LdltBackend::supernodal, "supernodal"},
}};
constexpr std::array<std::pair<FillOrdering, const char*>, 3> kOrderingNames{{
    {FillOrdering::automatic, "automatic"},
    {FillOrdering::amd, "amd"},
    {FillOrdering::nested_dissection, "nested-dissection"},
}};

template <class Enum, std::size_t N>
const char* name_of(Enum value, const std::array<std::pair<Enum, const char*>, N>& names) {
    for (const auto& [e, name] : names) {
        if (e == value) {
            return name;
        }
    }
    return names.front().second;
}

// "what must be a, b or c, not 'x'" for an unknown name.
template <class Enum, std::size_t N>
Enum parse_name(const std::string& text, const std::array<std::pair<Enum, const char*>, N>& names,
                const char* what) {
    std::string list;
    for (std::size_t k = 0; k < N; ++k) {
        if (text == names[k].second) {
            return names[k].first;
        }
        list += (k == 0 ? "" : k + 1 == N ? " or " : ", ") + std::string(names[k].second);
    }
    throw InvalidInput(std::string(what) + " must be " + list + ", not '" + text + "'");
}

} // namespace

const char* to_string(LdltBackend backend) {
    return name_of(backend, kBackendNames);
}

LdltBackend parse_ldlt_backend(const std::string& name) {
    return parse_name(name, kBackendNames, "solver backend");
}

const char* to_string(FillOrdering ordering) {
    return name_of(ordering, kOrderingNames);
}

FillOrdering parse_fill_ordering(const std::string& name) {
    return parse_name(name, kOrderingNames, "fill-reducing ordering");
}

SharedPatternOrdering::SharedPatternOrdering(const Eigen::SparseMatrix<double>& pattern,
                                             LdltBackend backend, const Eigen::MatrixX3d* positions,
                                             FillOrdering ordering) {
    const int n = static_cast<int>(pattern.rows());
    if (pattern.rows() != pattern.cols() || !pattern.isCompressed()) {
        throw SolverError("shared-pattern factorization needs a square compressed matrix");
    }
    // SuiteSparse AMD (2–7× faster than Eigen's port on grid-like meshes) also reports the
    // factor's size and flops for this ordering, which choose the backend below.
    std::vector<int> order(static_cast<size_t>(n));
    double control[AMD_CONTROL], info[AMD_INFO];
    amd_defaults(control);
    const int status =
        amd_order(n, pattern.outerIndexPtr(), pattern.innerIndexPtr(), order.data(), control, info);
    if (status != AMD_OK && status != AMD_OK_BUT_JUMBLED) {
        throw SolverError("AMD ordering failed (status " + std::to_string(status) + ")");
    }
    factor_nonzeros_ = info[AMD_LNZ];
    // Σ (c_j + 1)² over the columns of L = 2·(LDLᵀ multiply-subtract pairs) + nnz(L) + n.
    factor_flops_ = 2.0 * info[AMD_NMULTSUBS_LDL] + info[AMD_LNZ] + n;
    if (backend == LdltBackend::automatic) {
        const bool dense = factor_nonzeros_ > kSupernodalEntriesPerColumn * n;
        backend_ =
            dense || factor_flops_ >= kSupernodalFlopsPerEntry * std::max(factor_nonzeros_, 1.0)
                ? LdltBackend::supernodal
                : LdltBackend::simplicial;
    } else {
        backend_ = backend;
    }
    if (ordering == FillOrdering::nested_dissection && positions == nullptr) {
        throw InvalidInput("nested dissection ordering needs vertex positions");
    }
    // A fill-heavy factor: nested dissection may need far fewer flops and entries (grids).
    const bool try_dissection =
        ordering == FillOrdering::nested_dissection ||
        (ordering == FillOrdering::automatic && positions != nullptr &&
         backend_ == LdltBackend::supernodal &&
         factor_flops_ >= kDissectionFlopsPerEntry * static_cast<double>(pattern.nonZeros()));
    if (try_dissection) {
        FillReducingOrdering nd = nested_dissection_ordering(pattern, *positions);
        const bool better =
            nd.factor_flops < factor_flops_ && nd.factor_nonzeros < factor_nonzeros_;
        if (ordering == FillOrdering::nested_dissection || better) {
            order = std::move(nd.order);
            factor_nonzeros_ = nd.factor_nonzeros;
            factor_flops_ = nd.factor_flops;
            nested_dissection_ = true;
        }
    }
    perm_.resize(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) {
        perm_[order[k]] = k; // order[k] = the original row eliminated k-th
    }
    // Entry (i, j) of A goes to (perm[i], perm[j]); keep the upper one of each symmetric pair.
    const int* outer = pattern.outerIndexPtr();
    const int* inner = pattern.innerIndexPtr();
    std::vector<int> count(static_cast<size_t>(n) + 1, 0);
    for (int j = 0; j < n; ++j) {
        for (int k = outer[j]; k < outer[j + 1]; ++k) {
            const int pi = perm_[inner[k]], pj = perm_[j];
            if (pi <= pj) {
                ++count[pj + 1];
            }
        }
    }
    for (int j = 0; j < n; ++j) {
        count[j + 1] += count[j];
    }
    const int nnz = count[n];
    std::vector<int> rows(static_cast<size_t>(nnz));
    map_.resize(static_cast<size_t>(nnz));
    std::vector<int> fill(count.begin(), count.end() - 1);
    for (int j = 0; j < n; ++j) {
        for (int k = outer[j]; k < outer[j + 1]; ++k) {
            const int pi = perm_[inner[k]], pj = perm_[j];
            if (pi <= pj) {
                rows[fill[pj]] = pi;
                map_[fill[pj]] = k;
                ++fill[pj];
            }
        }
    }
    // Sort each column by row, carrying the value map.
    std::vector<std::pair<int, int>> col;
    for (int j = 0; j < n; ++j) {
        col.clear();
        for (int k = count[j]; k < count[j + 1]; ++k) {
            col.emplace_back(rows[k], map_[k]);
        }
        std::sort(col.begin(), col.end());
        for (int k = count[j]; k < count[j + 1]; ++k) {
            rows[k] = col[k - count[j]].first;
            map_[k] = col[k - count[j]].second;
        }
    }
    upper_.resize(n, n);
    upper_.resizeNonZeros(nnz);
    std::copy(count.begin(), count.end(), upper_.outerIndexPtr());
    std::copy(rows.begin(), rows.end(), upper_.innerIndexPtr());
    std::fill(upper_.valuePtr(), upper_.valuePtr() + nnz, 0.0);

    if (backend_ == LdltBackend::supernodal) {
        symbolic_ = std::make_shared<const CholmodSymbolic>(upper_);
    }
}

SharedPatternLdlt::SharedPatternLdlt(std::shared_ptr<const SharedPatternOrdering> ordering)
    : ordering_(std::move(ordering)) {
    if (ordering_->backend() == LdltBackend::supernodal) {
        // CHOLMOD copies what it needs: the values live only during factorize().
        cholmod_ = std::make_unique<CholmodFactor>(ordering_->cholmod_symbolic());
    } else {
        upper_ = ordering_->permuted_upper();
        ldlt_.analyzePattern(upper_);
    }
    scratch_.resize(ordering_->size());
}

SharedPatternLdlt::~SharedPatternLdlt() = default;

void SharedPatternLdlt::factorize(const double* values) {
    std::vector<double> none;
    factorize_from(values, none);
}

void SharedPatternLdlt::factorize(std::vector<double>&& values) {
    factorize_from(values.data(), values);
}

void SharedPatternLdlt::factorize_from(const double* values, std::vector<double>& owner) {
    const std::vector<int>& map = ordering_->value_map();
    if (cholmod_) {
        std::vector<double> permuted(map.size());
        for (size_t k = 0; k < map.size(); ++k) {
            permuted[k] = values[map[k]];
        }
        owner = std::vector<double>();
        cholmod_->factorize(ordering_->permuted_upper(), permuted.data());
        return;
    }
    double* dst = upper_.valuePtr();
    for (size_t k = 0; k < map.size(); ++k) {
        dst[k] = values[map[k]];
    }
    owner = std::vector<double>();
    ldlt_.factorize(upper_);
    if (ldlt_.info() != Eigen::Success || !(ldlt_.vectorD().minCoeff() > 0.0)) {
        throw SolverError("sparse LDLT factorization failed (matrix not positive definite)");
    }
}

void SharedPatternLdlt::simplicial_solve_in_place(Eigen::Ref<Eigen::VectorXd> y) const {
    ldlt_.matrixL().solveInPlace(y);
    y.array() /= ldlt_.vectorD().array();
    ldlt_.matrixU().solveInPlace(y);
}

void SharedPatternLdlt::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
    const std::vector<int>& p = ordering_->perm();
    const Eigen::Index n = ordering_->size();
    for (Eigen::Index i = 0; i < n; ++i) {
        scratch_[p[i]] = b[i];
    }
    if (cholmod_) {
        cholmod_->solve_in_place(scratch_);
    } else {
        simplicial_solve_in_place(scratch_);
    }
    x.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        x[i] = scratch_[p[i]];
    }
}

Eigen::VectorXd SharedPatternLdlt::solve(const Eigen::VectorXd& b) const {
    Eigen::VectorXd x;
    solve(b, x);
    return x;
}

void SharedPatternLdlt::solve(const Eigen::MatrixX3d& B, Eigen::MatrixX3d& X) const {
    const std::vector<int>& p = ordering_->perm();
    const Eigen::Index n = ordering_->size();
    Eigen::MatrixXd& Y = columns_scratch_;
    Y.resize(n, 3);
    for (int c = 0; c < 3; ++c) {
        for (Eigen::Index i = 0; i < n; ++i) {
            Y(p[i], c) = B(i, c);
        }
    }
    if (cholmod_) {
        cholmod_->solve_in_place(Y);
    } else {
        auto solve_column = [&](int c) {
            simplicial_solve_in_place(Y.col(c));
        };
        if (n >= kParallelSolveRows) {
            std::thread first(solve_column, 0);
            std::thread second(solve_column, 1);
            solve_column(2);
            first.join();
            second.join();
        } else {
            for (int c = 0; c < 3; ++c) {
                solve_column(c);
            }
        }
    }
    X.resize(n, 3);
    for (int c = 0; c < 3; ++c) {
        for (Eigen::Index i = 0; i < n; ++i) {
            X(i, c) = Y(p[i], c);
        }
    }
}

} // namespace ramus::geometry
