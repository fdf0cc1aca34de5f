#include "geometry/geodesic/intrinsic_heat_operators.h"

#include "geometry/error.h"
#include "geometry/operators/triangle_geometry.h"

#include <algorithm>
#include <utility>

namespace ramus::geometry {
namespace {

// Slot of row `row` in the sorted column `col` of a compressed pattern (which holds it).
int slot_of(const Eigen::SparseMatrix<double>& P, int col, int row) {
    const int* inner = P.innerIndexPtr();
    const int* begin = inner + P.outerIndexPtr()[col];
    const int* end = inner + P.outerIndexPtr()[col + 1];
    return static_cast<int>(std::lower_bound(begin, end, row) - inner);
}

// Appends the element Laplacian of one face (weight w_k on the edge opposite corner k), times
// `sign`, as slot terms.
void add_element(const Eigen::SparseMatrix<double>& P, const std::vector<int>& diagonal,
                 const int v[3], const Eigen::Vector3d& w, double sign,
                 std::vector<std::pair<int, double>>& terms) {
    for (int k = 0; k < 3; ++k) {
        const int i = v[(k + 1) % 3], j = v[(k + 2) % 3];
        if (i == j) {
            continue; // a loop edge of a Δ-complex: u_i − u_i, no stiffness
        }
        const double s = sign * w[k];
        terms.emplace_back(slot_of(P, j, i), s);
        terms.emplace_back(slot_of(P, i, j), s);
        terms.emplace_back(diagonal[i], -s);
        terms.emplace_back(diagonal[j], -s);
    }
}

} // namespace

void IntrinsicHeatOperators::scatter(const Eigen::SparseMatrix<double>& L, double scale,
                                     double* out) const {
    // Between two extra entries the pattern is L's, shifted by the extras before: runs of
    // straight scaled copies.
    const double* values = L.valuePtr();
    Eigen::Index src = 0, dst = 0;
    for (const int slot : extra_slots) {
        for (; dst < slot; ++src, ++dst) {
            out[dst] = scale * values[src];
        }
        out[dst++] = 0.0;
    }
    for (; src < L.nonZeros(); ++src, ++dst) {
        out[dst] = scale * values[src];
    }
}

IntrinsicHeatOperators intrinsic_heat_operators(const Eigen::MatrixX3d& V,
                                                const Eigen::MatrixX3i& F,
                                                const Eigen::SparseMatrix<double>& L,
                                                const IntrinsicTriangulation& T) {
    const int n = static_cast<int>(L.rows());
    if (T.F.rows() != F.rows() || V.rows() != n) {
        throw InvalidInput("intrinsic triangulation does not match the mesh");
    }
    IntrinsicHeatOperators ops;
    ops.face_changed = T.face_changed;
    // Edges of changed faces that L lacks (the flipped edges' new vertex pairs).
    const int* outer = L.outerIndexPtr();
    const int* inner = L.innerIndexPtr();
    auto in_l = [&](int col, int row) {
        return std::binary_search(inner + outer[col], inner + outer[col + 1], row);
    };
    std::vector<std::pair<int, int>> extra; // (column, row)
    for (Eigen::Index f = 0; f < T.F.rows(); ++f) {
        if (!T.face_changed[f]) {
            continue;
        }
        for (int k = 0; k < 3; ++k) {
            const int i = T.F(f, (k + 1) % 3), j = T.F(f, (k + 2) % 3);
            if (i != j && !in_l(j, i)) {
                extra.emplace_back(j, i);
                extra.emplace_back(i, j);
            }
        }
    }
    std::sort(extra.begin(), extra.end());
    extra.erase(std::unique(extra.begin(), extra.end()), extra.end());
    // The union pattern: each column of L merged with its extra rows (structure only).
    Eigen::SparseMatrix<double>& P = ops.pattern;
    P.resize(n, n);
    P.resizeNonZeros(L.nonZeros() + static_cast<Eigen::Index>(extra.size()));
    {
        int* p_outer = P.outerIndexPtr();
        int* p_inner = P.innerIndexPtr();
        size_t x = 0;
        int out = 0;
        for (int c = 0; c < n; ++c) {
            p_outer[c] = out;
            int k = outer[c];
            while (k < outer[c + 1] || (x < extra.size() && extra[x].first == c)) {
                const bool take_extra = x < extra.size() && extra[x].first == c &&
                                        (k == outer[c + 1] || extra[x].second < inner[k]);
                if (take_extra) {
                    ops.extra_slots.push_back(out);
                }
                p_inner[out++] = take_extra ? extra[x++].second : inner[k++];
            }
        }
        p_outer[n] = out;
    }
    ops.diagonal.resize(static_cast<size_t>(n));
    for (int v = 0; v < n; ++v) {
        ops.diagonal[v] = slot_of(P, v, v);
    }
    // L_i − L = Σ over changed faces (intrinsic element − input element); M_i − M likewise.
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        if (!T.face_changed[f]) {
            continue;
        }
        // The input face, exactly as cotan_laplacian.cpp and mass_matrix.cpp assemble it.
        const int in[3] = {F(f, 0), F(f, 1), F(f, 2)};
        const Eigen::Vector3d p[3] = {V.row(in[0]), V.row(in[1]), V.row(in[2])};
        const double dbl_in = detail::guarded_double_area(p[0], p[1], p[2]);
        if (dbl_in > 0.0) {
            Eigen::Vector3d w;
            for (int k = 0; k < 3; ++k) {
                const int ki = (k + 1) % 3, kj = (k + 2) % 3;
                w[k] = 0.5 * (p[ki] - p[k]).dot(p[kj] - p[k]) / dbl_in;
            }
            add_element(P, ops.diagonal, in, w, -1.0, ops.laplacian_change);
        }
        IntrinsicFace face;
        face.v = {T.F(f, 0), T.F(f, 1), T.F(f, 2)};
        face.edge = {T.edges(f, 0), T.edges(f, 1), T.edges(f, 2)};
        const Eigen::Vector3d l(T.length(f, 0), T.length(f, 1), T.length(f, 2));
        const double dbl = guarded_double_area_from_lengths(l[0], l[1], l[2]);
        if (dbl > 0.0) {
            face.weight = 0.5 * cotangents_from_lengths(l, dbl);
            face.area = 0.5 * dbl;
            add_element(P, ops.diagonal, face.v.data(), face.weight, 1.0, ops.laplacian_change);
        }
        for (int k = 0; k < 3; ++k) {
            ops.mass_change.emplace_back(in[k], -0.5 * dbl_in / 3.0);
            ops.mass_change.emplace_back(face.v[k], face.area / 3.0);
        }
        ops.faces.push_back(face);
    }
    return ops;
}

} // namespace ramus::geometry
