#include "geometry/operators/cotan_laplacian.h"

#include "geometry/error.h"
#include "geometry/operators/triangle_geometry.h"

#include <algorithm>
#include <string>

namespace ramus::geometry {
namespace {

void check_indices(const Eigen::MatrixX3i& F, Eigen::Index vertex_count) {
    if (F.size() > 0 && (F.minCoeff() < 0 || F.maxCoeff() >= vertex_count)) {
        throw InvalidInput("triangle vertex index out of range (" + std::to_string(vertex_count) +
                           " vertices)");
    }
}

// Slot of row `row` in the (sorted) column `col`.
int find_slot(const Eigen::SparseMatrix<double>& L, int col, int row) {
    const int* inner = L.innerIndexPtr();
    const int* begin = inner + L.outerIndexPtr()[col];
    const int* end = inner + L.outerIndexPtr()[col + 1];
    const int* it = std::lower_bound(begin, end, row);
    return static_cast<int>(it - inner);
}

} // namespace

CotanLaplacianAssembler::CotanLaplacianAssembler(const Eigen::MatrixX3i& F,
                                                 Eigen::Index vertex_count)
    : F_(F) {
    check_indices(F, vertex_count);
    const int n = static_cast<int>(vertex_count);
    const Eigen::Index m = F.rows();
    // Bucket the directed edges (and the diagonal) by column, then sort/unique each column.
    std::vector<int> start(static_cast<size_t>(n) + 1, 0);
    for (Eigen::Index f = 0; f < m; ++f) {
        for (int k = 0; k < 3; ++k) {
            start[F(f, k) + 1] += 2; // each corner is in two edges of this face
        }
    }
    for (int v = 0; v < n; ++v) {
        start[v + 1] += start[v] + 1; // +1: the diagonal
    }
    std::vector<int> rows(static_cast<size_t>(start[n]));
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int v = 0; v < n; ++v) {
        rows[fill[v]++] = v;
    }
    for (Eigen::Index f = 0; f < m; ++f) {
        for (int k = 0; k < 3; ++k) {
            const int i = F(f, (k + 1) % 3), j = F(f, (k + 2) % 3);
            rows[fill[j]++] = i;
            rows[fill[i]++] = j;
        }
    }
    L_.resize(n, n);
    std::vector<int> outer(static_cast<size_t>(n) + 1, 0);
    int nnz = 0;
    for (int v = 0; v < n; ++v) {
        auto b = rows.begin() + start[v], e = rows.begin() + start[v + 1];
        std::sort(b, e);
        const auto u = std::unique(b, e);
        outer[v] = nnz;
        std::copy(b, u, rows.begin() + nnz); // compact in place (nnz <= start[v])
        nnz += static_cast<int>(u - b);
    }
    outer[n] = nnz;
    L_.resizeNonZeros(nnz);
    std::copy(outer.begin(), outer.end(), L_.outerIndexPtr());
    std::copy(rows.begin(), rows.begin() + nnz, L_.innerIndexPtr());
    std::fill(L_.valuePtr(), L_.valuePtr() + nnz, 0.0);

    diag_slot_.resize(static_cast<size_t>(n));
    for (int v = 0; v < n; ++v) {
        diag_slot_[v] = find_slot(L_, v, v);
    }
    edge_slot_.resize(static_cast<size_t>(m) * 6);
    for (Eigen::Index f = 0; f < m; ++f) {
        for (int k = 0; k < 3; ++k) {
            const int i = F(f, (k + 1) % 3), j = F(f, (k + 2) % 3);
            edge_slot_[6 * f + 2 * k] = find_slot(L_, j, i);
            edge_slot_[6 * f + 2 * k + 1] = find_slot(L_, i, j);
        }
    }
}

void CotanLaplacianAssembler::assemble_values(const Eigen::MatrixX3d& V, double* values) const {
    if (V.rows() != L_.rows()) {
        throw InvalidInput("vertex count changed since the Laplacian pattern was built");
    }
    std::fill(values, values + L_.nonZeros(), 0.0);
    const Eigen::Index m = F_.rows();
    for (Eigen::Index f = 0; f < m; ++f) {
        const int a = F_(f, 0), b = F_(f, 1), c = F_(f, 2);
        const Eigen::Vector3d pa = V.row(a), pb = V.row(b), pc = V.row(c);
        const double dbl = detail::guarded_double_area(pa, pb, pc);
        if (dbl <= 0.0) {
            continue; // all corners coincide: no stiffness
        }
        const Eigen::Vector3d p[3] = {pa, pb, pc};
        const int idx[3] = {a, b, c};
        for (int k = 0; k < 3; ++k) {
            // Corner k, opposite edge (i, j): weight ½ cot θ_k = ½ (u·v)/|u×v|.
            const int ki = (k + 1) % 3, kj = (k + 2) % 3;
            const double w = 0.5 * (p[ki] - p[k]).dot(p[kj] - p[k]) / dbl;
            values[edge_slot_[6 * f + 2 * k]] += w;
            values[edge_slot_[6 * f + 2 * k + 1]] += w;
            values[diag_slot_[idx[ki]]] -= w;
            values[diag_slot_[idx[kj]]] -= w;
        }
    }
}

const Eigen::SparseMatrix<double>& CotanLaplacianAssembler::assemble(const Eigen::MatrixX3d& V) {
    assemble_values(V, L_.valuePtr());
    return L_;
}

Eigen::SparseMatrix<double> cotan_laplacian(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
    CotanLaplacianAssembler assembler(F, V.rows());
    assembler.assemble(V);
    return assembler.matrix();
}

} // namespace ramus::geometry
