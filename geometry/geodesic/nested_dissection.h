#pragma once
// Fill-reducing ordering for mesh matrices by geometric nested dissection (George 1973; Miller,
// Teng, Thurston & Vavasis 1998): each part of the vertex set is cut at the median of x, y or z —
// whichever axis gives the smallest separator, not simply the widest one — the vertices of one
// half that touch the other half become the separator, and both halves recurse down to
// `leaf_size` vertices. CAMD (SuiteSparse's constrained minimum degree) then orders every vertex
// under the constraint "each separator after everything it separates": CHOLMOD's NESDIS scheme
// with the graph partitioner replaced by coordinate cuts, which a surface embedded in 3-D makes
// cheap (O(n log n), no multilevel coarsening).
//
// Why: on grid-like meshes (uniform quads, subdivided surfaces) minimum degree fills in more and
// costs far more flops than dissection (torus grid, 500k vertices: AMD 85 entries per column and
// 4.5e10 flops, this 64 and 1.8e10, ~0.35 s), and the factors set the pipeline's peak memory.
// CHOLMOD's own METIS ordering reached 60 entries per column but took 2.7 s there. Vessel trees
// order better with plain AMD (SharedPatternOrdering tries both when the AMD factor is
// fill-heavy and keeps the one with fewer flops).
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

namespace ramus::geometry {

struct FillReducingOrdering {
    /// order[k] = the original row eliminated k-th (a permutation of 0..n−1).
    std::vector<int> order;
    /// Entries of L below the diagonal and Σ (c_j + 1)² over its column counts, for this order.
    double factor_nonzeros = 0.0;
    double factor_flops = 0.0;
};

/// Nested dissection of the symmetric `pattern` (square, compressed, both triangles stored;
/// values ignored) whose row i is the point `positions.row(i)`. Parts of at most `leaf_size`
/// vertices are left to CAMD. Throws SolverError when CAMD fails.
FillReducingOrdering nested_dissection_ordering(const Eigen::SparseMatrix<double>& pattern,
                                                const Eigen::MatrixX3d& positions,
                                                int leaf_size = 256);

} // namespace ramus::geometry
