// Geometric nested dissection (geometry/geodesic/nested_dissection.h): a valid permutation on
// every input, its reported fill is the fill of the factor it produces, it beats minimum degree
// on grids (the reason it exists), and the geodesic solver uses it there with unchanged results.
#include "geometry/error.h"
#include "geometry/geodesic/heat_geodesic.h"
#include "geometry/geodesic/nested_dissection.h"
#include "geometry/geodesic/shared_pattern_ldlt.h"
#include "geometry/operators/cotan_laplacian.h"
#include "geometry/shapes/primitives.h"
#include "tests/support/factor_count.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <numeric>

namespace ramus::geometry {
namespace {

bool is_permutation_of_n(const std::vector<int>& order, int n) {
    std::vector<int> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    std::vector<int> expected(static_cast<size_t>(n));
    std::iota(expected.begin(), expected.end(), 0);
    return sorted == expected;
}

// Eigen's count of the factor's entries when A (pattern) is eliminated in `order`.
double eigen_factor_nonzeros(const Eigen::SparseMatrix<double>& pattern,
                             const std::vector<int>& order) {
    const int n = static_cast<int>(pattern.rows());
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> P(n);
    for (int k = 0; k < n; ++k) {
        P.indices()[order[k]] = k; // row order[k] goes to k
    }
    Eigen::SparseMatrix<double> A(n, n);
    A = pattern.twistedBy(P);
    return test::simplicial_factor_nonzeros(A);
}

TEST(NestedDissection, ReportsTheFillOfTheFactorItProduces) {
    const Mesh m = make_torus(3.0, 1.0, 90, 40);
    const Eigen::SparseMatrix<double> L = cotan_laplacian(m.V, m.F);
    const FillReducingOrdering nd = nested_dissection_ordering(L, m.V, 64);
    ASSERT_TRUE(is_permutation_of_n(nd.order, static_cast<int>(L.rows())));
    EXPECT_EQ(nd.factor_nonzeros, eigen_factor_nonzeros(L, nd.order));
    EXPECT_GT(nd.factor_flops, nd.factor_nonzeros);
}

TEST(NestedDissection, FillsInLessThanMinimumDegreeOnAGrid) {
    // A 300×300 torus grid (90k vertices): AMD 60 entries per column and 2.1e9 flops (3400 per
    // entry of A: dissection is tried), dissection 53 and 1.4e9 (at 500k vertices: 85 vs 64,
    // 4.5e10 vs 1.8e10).
    const Mesh m = make_torus(3.0, 1.0, 300, 300);
    const Eigen::SparseMatrix<double> L = cotan_laplacian(m.V, m.F);
    const SharedPatternOrdering amd(L, LdltBackend::supernodal);
    const FillReducingOrdering nd = nested_dissection_ordering(L, m.V);
    EXPECT_FALSE(amd.nested_dissection());
    EXPECT_LT(nd.factor_nonzeros, 0.96 * amd.factor_nonzeros());
    EXPECT_LT(nd.factor_flops, 0.7 * amd.factor_flops());
    // Given the positions, the automatic choice takes the dissection.
    const SharedPatternOrdering chosen(L, LdltBackend::supernodal, &m.V);
    EXPECT_TRUE(chosen.nested_dissection());
    EXPECT_EQ(chosen.factor_nonzeros(), nd.factor_nonzeros);
}

TEST(NestedDissection, IsNotTriedWhereItCannotPayBack) {
    // 10k-vertex torus grid: AMD needs ~1000 flops per entry of A, dissection is not worth its
    // own cost there; asked for explicitly, it is used.
    const Mesh m = make_torus(3.0, 1.0, 100, 100);
    const Eigen::SparseMatrix<double> L = cotan_laplacian(m.V, m.F);
    const SharedPatternOrdering automatic(L, LdltBackend::supernodal, &m.V);
    EXPECT_FALSE(automatic.nested_dissection());
    EXPECT_LT(automatic.factor_flops(), kDissectionFlopsPerEntry * L.nonZeros());
    const SharedPatternOrdering forced(L, LdltBackend::supernodal, &m.V,
                                       FillOrdering::nested_dissection);
    EXPECT_TRUE(forced.nested_dissection());
    EXPECT_THROW(
        SharedPatternOrdering(L, LdltBackend::supernodal, nullptr, FillOrdering::nested_dissection),
        InvalidInput);
    for (FillOrdering o :
         {FillOrdering::automatic, FillOrdering::amd, FillOrdering::nested_dissection}) {
        EXPECT_EQ(parse_fill_ordering(to_string(o)), o);
    }
    EXPECT_THROW((void)parse_fill_ordering("metis"), InvalidInput);
}

TEST(NestedDissection, HandlesCoincidentPointsAndSeveralComponents) {
    // Two tori side by side, then every position collapsed to one point (no axis can cut).
    Mesh a = make_torus(3.0, 1.0, 40, 20);
    const Mesh b = make_torus(3.0, 1.0, 30, 12);
    const Eigen::Index na = a.V.rows();
    Mesh both;
    both.V.resize(na + b.V.rows(), 3);
    both.V << a.V, (b.V.rowwise() + Eigen::RowVector3d(10.0, 0.0, 0.0));
    both.F.resize(a.F.rows() + b.F.rows(), 3);
    both.F << a.F, (b.F.array() + static_cast<int>(na)).matrix();
    const Eigen::SparseMatrix<double> L = cotan_laplacian(both.V, both.F);
    const int n = static_cast<int>(L.rows());
    const FillReducingOrdering apart = nested_dissection_ordering(L, both.V, 32);
    EXPECT_TRUE(is_permutation_of_n(apart.order, n));
    EXPECT_EQ(apart.factor_nonzeros, eigen_factor_nonzeros(L, apart.order));
    const Eigen::MatrixX3d collapsed = Eigen::MatrixX3d::Zero(n, 3);
    const FillReducingOrdering flat = nested_dissection_ordering(L, collapsed, 32);
    EXPECT_TRUE(is_permutation_of_n(flat.order, n));
    EXPECT_EQ(flat.factor_nonzeros, eigen_factor_nonzeros(L, flat.order));
}

TEST(NestedDissection, GeodesicsAreUnchangedByTheOrdering) {
    // Same matrices, another elimination order: G agrees with the simplicial AMD solve.
    const Mesh m = make_torus(3.0, 1.0, 100, 100);
    HeatGeodesicOptions simplicial, supernodal;
    simplicial.backend = LdltBackend::simplicial;
    supernodal.backend = LdltBackend::supernodal;
    supernodal.ordering = FillOrdering::nested_dissection;
    const HeatGeodesicSolver a(m.V, m.F, simplicial);
    const HeatGeodesicSolver b(m.V, m.F, supernodal);
    EXPECT_FALSE(a.setup_timings().nested_dissection);
    EXPECT_TRUE(b.setup_timings().nested_dissection);
    const Eigen::VectorXd ga = a.distance(17), gb = b.distance(17);
    EXPECT_LT((ga - gb).cwiseAbs().maxCoeff(), 1e-8 * ga.maxCoeff());
}

} // namespace
} // namespace ramus::geometry
