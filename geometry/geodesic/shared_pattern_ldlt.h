#pragma once
// Several sparse LDLᵀ factorizations of symmetric matrices that share one sparsity pattern
// (the heat step M − tL, its Dirichlet variant and the Poisson matrix −L + εM all have the
// pattern of L). The fill-reducing AMD ordering and the permuted pattern are computed once
// (SharedPatternOrdering; SuiteSparse AMD, or geometric nested dissection where that fills in
// less); each SharedPatternLdlt then only runs Eigen's cheap symbolic pass on the pre-permuted
// upper triangle and factorizes values scattered straight into it — no second ordering, no
// per-factorization copy (../shared/SOLVERS.md: one analysis, simplicial LDLᵀ + AMD).
//
// Backend: Eigen's simplicial LDLᵀ is fastest while the factor stays sparse and its columns short
// (vessel trees up to ~10^5 vertices); longer columns (finer meshes, grids) go to CHOLMOD's
// supernodal LLᵀ (geometry/geodesic/cholmod_supernodal.h), whose dense supernode kernels win
// once there is enough work per entry. The automatic choice takes the factor's size and flops
// Σ (c_j + 1)² that SuiteSparse AMD reports with the ordering: supernodal when nnz(L) >
// kSupernodalEntriesPerColumn · n or flops / nnz(L) ≥ kSupernodalFlopsPerEntry. Measured here
// (`ramus bench geometry --backend ...`, ordering + factorization ms, simplicial vs supernodal):
// pulmonary_tree_capped (flops/nnz(L) 72) 209 vs 351; midpoint-subdivided cerebral tree (117)
// 651 vs 492; fertility (124) 139 vs 82; subdivided pulmonary, 878k triangles (142) 2326 vs 1517;
// subdivided aortic arch (148) 612 vs 384. CHOLMOD's own switch is the same ratio at 40.
#include "geometry/geodesic/cholmod_supernodal.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <memory>
#include <string>
#include <vector>

namespace ramus::geometry {

enum class LdltBackend {
    automatic,  ///< from the fill estimate (see above)
    simplicial, ///< Eigen SimplicialLDLT
    supernodal, ///< CHOLMOD supernodal LLᵀ
};

/// "automatic" | "simplicial" | "supernodal"; parse throws InvalidInput on anything else.
const char* to_string(LdltBackend backend);
LdltBackend parse_ldlt_backend(const std::string& name);

enum class FillOrdering {
    /// AMD; on fill-heavy (supernodal) factors whose AMD flops reach kDissectionFlopsPerEntry
    /// per stored entry of A, nested dissection is tried too and kept when it needs fewer flops
    /// and fewer entries.
    automatic,
    amd,               ///< SuiteSparse AMD only
    nested_dissection, ///< geometric nested dissection + CAMD (needs positions)
};

/// "automatic" | "amd" | "nested-dissection"; parse throws InvalidInput on anything else.
const char* to_string(FillOrdering ordering);
FillOrdering parse_fill_ordering(const std::string& name);

inline constexpr double kSupernodalFlopsPerEntry = 100.0;
inline constexpr double kSupernodalEntriesPerColumn = 60.0;
/// Dissection costs ~130 ns per stored entry of A here and saves ~40–60% of a grid's flops
/// (≈ 2.5e10 per second and factorization); below this many AMD flops per entry it cannot pay
/// back (100k-triangle torus grid: ~1700, not tried; 1M-triangle grids: 6000–13000, tried;
/// 1M-triangle tube tree: ~2000, not tried).
inline constexpr double kDissectionFlopsPerEntry = 3000.0;

class SharedPatternOrdering {
public:
    /// `pattern`: a square, compressed, structurally symmetric matrix with every diagonal entry
    /// stored (values ignored). Runs the CHOLMOD analysis too when the backend is supernodal.
    /// `positions` (one point per row, e.g. the mesh vertices) enable geometric nested
    /// dissection (nested_dissection.h), chosen as FillOrdering says; without them the ordering
    /// is AMD (InvalidInput if nested_dissection is asked for).
    explicit SharedPatternOrdering(const Eigen::SparseMatrix<double>& pattern,
                                   LdltBackend backend = LdltBackend::automatic,
                                   const Eigen::MatrixX3d* positions = nullptr,
                                   FillOrdering ordering = FillOrdering::automatic);

    [[nodiscard]] Eigen::Index size() const { return upper_.rows(); }
    /// Upper triangle of P·A·Pᵀ (pattern only; values are scratch).
    [[nodiscard]] const Eigen::SparseMatrix<double>& permuted_upper() const { return upper_; }
    /// For each stored entry of permuted_upper(), the index into the original matrix's values.
    [[nodiscard]] const std::vector<int>& value_map() const { return map_; }
    /// new index of original row i: perm()[i].
    [[nodiscard]] const std::vector<int>& perm() const { return perm_; }
    /// The backend chosen (never automatic).
    [[nodiscard]] LdltBackend backend() const { return backend_; }
    /// Entries of L below the diagonal and Σ (c_j + 1)² over its column counts c_j, for this
    /// ordering (from AMD's symbolic count).
    [[nodiscard]] double factor_nonzeros() const { return factor_nonzeros_; }
    [[nodiscard]] double factor_flops() const { return factor_flops_; }
    /// Whether the ordering in use is the nested dissection one (else AMD).
    [[nodiscard]] bool nested_dissection() const { return nested_dissection_; }
    /// The CHOLMOD analysis (supernodal backend only, else null).
    [[nodiscard]] const std::shared_ptr<const CholmodSymbolic>& cholmod_symbolic() const {
        return symbolic_;
    }

private:
    Eigen::SparseMatrix<double> upper_;
    std::vector<int> map_;
    std::vector<int> perm_;
    LdltBackend backend_ = LdltBackend::simplicial;
    double factor_nonzeros_ = 0.0, factor_flops_ = 0.0;
    bool nested_dissection_ = false;
    std::shared_ptr<const CholmodSymbolic> symbolic_;
};

class SharedPatternLdlt {
public:
    explicit SharedPatternLdlt(std::shared_ptr<const SharedPatternOrdering> ordering);
    ~SharedPatternLdlt();

    /// Factorizes the matrix whose values (in the original pattern's order) are `values`.
    /// Throws SolverError when the matrix is not numerically positive definite.
    void factorize(const double* values);
    /// The same, taking the values: they are freed once copied into the ordering's layout,
    /// before the numeric factorization (which sets the peak memory) allocates its factor.
    void factorize(std::vector<double>&& values);
    /// Solves A x = b (b and x of length size(); may not alias).
    void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const;
    [[nodiscard]] Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
    /// Solves A X = B for three right-hand sides at once (one supernodal sweep, or the three
    /// simplicial back-substitutions on threads of their own on large systems).
    void solve(const Eigen::MatrixX3d& B, Eigen::MatrixX3d& X) const;

private:
    // `owner`: the values' vector where factorize took them (emptied once they are copied).
    void factorize_from(const double* values, std::vector<double>& owner);
    /// L·D·Lᵀ y = b in place on a right-hand side already in the factor's order (simplicial).
    void simplicial_solve_in_place(Eigen::Ref<Eigen::VectorXd> y) const;

    std::shared_ptr<const SharedPatternOrdering> ordering_;
    Eigen::SparseMatrix<double> upper_;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper, Eigen::NaturalOrdering<int>>
        ldlt_;
    std::unique_ptr<CholmodFactor> cholmod_; // supernodal backend
    mutable Eigen::VectorXd scratch_;
    mutable Eigen::MatrixXd columns_scratch_;
};

} // namespace ramus::geometry
