#pragma once
// Entries below the diagonal of the Cholesky factor of a symmetric pattern in its given order,
// counted by Eigen's own simplicial factorization: the reference for the fill counts that AMD,
// CAMD and the nested dissection report.
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <gtest/gtest.h>

namespace ramus::test {

/// `pattern`: square, with the upper triangle stored (the lower part, if any, is ignored).
inline double simplicial_factor_nonzeros(Eigen::SparseMatrix<double> pattern) {
    // Diagonally dominant values: no entry of the factor cancels to zero.
    for (Eigen::Index j = 0; j < pattern.outerSize(); ++j) {
        for (Eigen::SparseMatrix<double>::InnerIterator it(pattern, j); it; ++it) {
            it.valueRef() = it.row() == it.col() ? 100.0 : -1.0;
        }
    }
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper, Eigen::NaturalOrdering<int>>
        ldlt(pattern);
    EXPECT_EQ(ldlt.info(), Eigen::Success);
    const Eigen::SparseMatrix<double> L = ldlt.matrixL();
    return static_cast<double>(L.nonZeros() - pattern.rows()); // Eigen stores the unit diagonal
}

} // namespace ramus::test
