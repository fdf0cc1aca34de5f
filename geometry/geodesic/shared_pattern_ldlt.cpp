#include "geometry/geodesic/shared_pattern_ldlt.h"

#include "geometry/error.h"

#include <Eigen/OrderingMethods>
#include <algorithm>
#include <limits>
#include <numeric>

namespace ramus::geometry {

const char* to_string(LdltBackend backend) {
    switch (backend) {
    case LdltBackend::simplicial:
        return "simplicial";
    case LdltBackend::supernodal:
        return "supernodal";
    case LdltBackend::automatic:
        break;
    }
    return "automatic";
}

LdltBackend parse_ldlt_backend(const std::string& name) {
    for (LdltBackend b :
         {LdltBackend::automatic, LdltBackend::simplicial, LdltBackend::supernodal}) {
        if (name == to_string(b)) {
            return b;
        }
    }
    throw InvalidInput("solver backend must be automatic, simplicial or supernodal, not '" + name +
                       "'");
}

SharedPatternOrdering::SharedPatternOrdering(const Eigen::SparseMatrix<double>& pattern,
                                             LdltBackend backend) {
    const int n = static_cast<int>(pattern.rows());
    if (pattern.rows() != pattern.cols() || !pattern.isCompressed()) {
        throw SolverError("shared-pattern factorization needs a square compressed matrix");
    }
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> pinv;
    Eigen::AMDOrdering<int> amd;
    amd(pattern, pinv); // inverse permutation, as Eigen's simplicial solvers use it
    perm_.resize(static_cast<size_t>(n));
    if (pinv.size() == n) {
        const Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> p = pinv.inverse();
        for (int i = 0; i < n; ++i) {
            perm_[i] = p.indices()[i];
        }
    } else {
        std::iota(perm_.begin(), perm_.end(), 0);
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

    if (backend == LdltBackend::automatic) {
        // A factor this dense is supernodal's case whatever the flops: stop counting there.
        count_fill(kSupernodalEntriesPerColumn * n);
        backend_ = !fill_counted_ || factor_flops_ >=
                                         kSupernodalFlopsPerEntry * std::max(factor_nonzeros_, 1.0)
                       ? LdltBackend::supernodal
                       : LdltBackend::simplicial;
    } else {
        backend_ = backend;
    }
    if (backend_ == LdltBackend::supernodal) {
        symbolic_ = std::make_shared<const CholmodSymbolic>(upper_);
        if (!fill_counted_) {
            factor_nonzeros_ = symbolic_->factor_entries();
            factor_flops_ = symbolic_->flops();
            fill_counted_ = true;
        }
    }
}

// Row-subtree traversal of the elimination tree (as in Eigen's / CSparse's symbolic analysis):
// column k of the upper pattern marks, for each entry i < k, the path from i up to k in the
// tree, and every node on it gains an entry in row k of L. Stops (fill_counted_ = false) once
// more than `stop_nonzeros` entries are found.
void SharedPatternOrdering::count_fill(double stop_nonzeros) {
    const int n = static_cast<int>(upper_.rows());
    const int* outer = upper_.outerIndexPtr();
    const int* inner = upper_.innerIndexPtr();
    std::vector<int> parent(static_cast<size_t>(n), -1), tag(static_cast<size_t>(n), -1);
    std::vector<int> count(static_cast<size_t>(n), 0);
    long long nnz = 0;
    const auto stop = static_cast<long long>(std::min(stop_nonzeros, 9e18));
    fill_counted_ = true;
    for (int k = 0; k < n && fill_counted_; ++k) {
        tag[k] = k;
        for (int p = outer[k]; p < outer[k + 1]; ++p) {
            for (int i = inner[p]; i < k && tag[i] != k; i = parent[i]) {
                if (parent[i] == -1) {
                    parent[i] = k;
                }
                ++count[i];
                ++nnz;
                tag[i] = k;
            }
        }
        fill_counted_ = nnz <= stop;
    }
    double flops = 0.0;
    for (int j = 0; j < n; ++j) {
        const double c = count[j];
        flops += (c + 1.0) * (c + 1.0);
    }
    factor_nonzeros_ = static_cast<double>(nnz);
    factor_flops_ = flops;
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
    const std::vector<int>& map = ordering_->value_map();
    if (cholmod_) {
        std::vector<double> permuted(map.size());
        for (size_t k = 0; k < map.size(); ++k) {
            permuted[k] = values[map[k]];
        }
        cholmod_->factorize(ordering_->permuted_upper(), permuted.data());
        return;
    }
    double* dst = upper_.valuePtr();
    for (size_t k = 0; k < map.size(); ++k) {
        dst[k] = values[map[k]];
    }
    ldlt_.factorize(upper_);
    if (ldlt_.info() != Eigen::Success || !(ldlt_.vectorD().minCoeff() > 0.0)) {
        throw SolverError("sparse LDLT factorization failed (matrix not positive definite)");
    }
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
        ldlt_.matrixL().solveInPlace(scratch_);
        scratch_.array() /= ldlt_.vectorD().array();
        ldlt_.matrixU().solveInPlace(scratch_);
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

} // namespace ramus::geometry
