#pragma once
// Several sparse LDLᵀ factorizations of symmetric matrices that share one sparsity pattern
// (the heat step M − tL, its Dirichlet variant and the Poisson matrix −L + εM all have the
// pattern of L). The fill-reducing AMD ordering and the permuted pattern are computed once
// (SharedPatternOrdering); each SharedPatternLdlt then only runs Eigen's cheap symbolic pass on the
// pre-permuted upper triangle and factorizes values scattered straight into it — no second
// ordering, no per-factorization copy (../shared/SOLVERS.md: one analysis, simplicial LDLᵀ + AMD).
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <memory>
#include <vector>

namespace ramus::geometry {

class SharedPatternOrdering {
public:
    /// `pattern`: a square, compressed, structurally symmetric matrix with every diagonal entry
    /// stored (values ignored).
    explicit SharedPatternOrdering(const Eigen::SparseMatrix<double>& pattern);

    [[nodiscard]] Eigen::Index size() const { return upper_.rows(); }
    /// Upper triangle of P·A·Pᵀ (pattern only; values are scratch).
    [[nodiscard]] const Eigen::SparseMatrix<double>& permuted_upper() const { return upper_; }
    /// For each stored entry of permuted_upper(), the index into the original matrix's values.
    [[nodiscard]] const std::vector<int>& value_map() const { return map_; }
    /// new index of original row i: perm()[i].
    [[nodiscard]] const std::vector<int>& perm() const { return perm_; }

private:
    Eigen::SparseMatrix<double> upper_;
    std::vector<int> map_;
    std::vector<int> perm_;
};

class SharedPatternLdlt {
public:
    explicit SharedPatternLdlt(std::shared_ptr<const SharedPatternOrdering> ordering);

    /// Factorizes the matrix whose values (in the original pattern's order) are `values`.
    /// Throws SolverError when the matrix is not numerically positive definite.
    void factorize(const double* values);
    /// Solves A x = b (b and x of length size(); may not alias).
    void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const;
    [[nodiscard]] Eigen::VectorXd solve(const Eigen::VectorXd& b) const;

private:
    std::shared_ptr<const SharedPatternOrdering> ordering_;
    Eigen::SparseMatrix<double> upper_;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper, Eigen::NaturalOrdering<int>>
        ldlt_;
    mutable Eigen::VectorXd scratch_;
};

} // namespace ramus::geometry
