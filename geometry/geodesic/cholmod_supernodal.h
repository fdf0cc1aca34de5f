#pragma once
// Supernodal Cholesky (CHOLMOD, SuiteSparse) of symmetric positive definite matrices that share
// one sparsity pattern, for the fill-heavy matrices where Eigen's simplicial LDLᵀ degrades
// (grid-like meshes of ~10^6 triangles: ~47 s simplicial, ~3 s supernodal; ../shared/SOLVERS.md).
// The caller orders the matrix (SharedPatternOrdering's AMD); CHOLMOD only adds its weighted
// postorder. The symbolic analysis is computed once and copied into each numeric factor.
//
// Debian's CHOLMOD opens ~10^5 OpenMP regions per factorization with a fixed thread count; this
// file defines GOMP_parallel in the program so that every OpenMP region runs inline on the
// calling thread (2–3× faster here; the heat and Poisson factorizations run on threads of their
// own instead). This serializes all OpenMP in the process; nothing else in Ramus uses OpenMP.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>

namespace ramus::geometry {

class CholmodSymbolic {
public:
    /// Analysis of the (already permuted) upper triangle `upper` (square, compressed, sorted,
    /// diagonal stored). Throws SolverError when CHOLMOD fails (e.g. out of memory).
    explicit CholmodSymbolic(const Eigen::SparseMatrix<double>& upper);
    ~CholmodSymbolic();
    CholmodSymbolic(const CholmodSymbolic&) = delete;
    CholmodSymbolic& operator=(const CholmodSymbolic&) = delete;

    /// Stored entries of the supernodal factor (padding included) and its flop count.
    [[nodiscard]] double factor_entries() const;
    [[nodiscard]] double flops() const { return flops_; }

private:
    friend class CholmodFactor;
    struct State;
    std::unique_ptr<State> state_;
    double flops_ = 0.0;
};

class CholmodFactor {
public:
    explicit CholmodFactor(std::shared_ptr<const CholmodSymbolic> symbolic);
    ~CholmodFactor();
    CholmodFactor(const CholmodFactor&) = delete;
    CholmodFactor& operator=(const CholmodFactor&) = delete;

    /// LLᵀ of the matrix whose upper triangle has the pattern of `upper` (the one analyzed; its
    /// values are ignored) and the values `values` (one per stored entry). Throws SolverError
    /// when it is not numerically positive definite.
    void factorize(const Eigen::SparseMatrix<double>& upper, const double* values);
    /// Solves A x = b in place (x of the matrix's size). Not thread-safe (shared workspace).
    void solve_in_place(Eigen::VectorXd& x) const;
    /// Solves A X = B in place for the columns of X (#rows = the matrix's size; one supernodal
    /// sweep for all columns). Not thread-safe (shared workspace).
    void solve_in_place(Eigen::MatrixXd& X) const;

private:
    void solve_columns_in_place(double* x, Eigen::Index rows, Eigen::Index columns) const;

    struct State;
    std::shared_ptr<const CholmodSymbolic> symbolic_;
    std::unique_ptr<State> state_;
};

} // namespace ramus::geometry
