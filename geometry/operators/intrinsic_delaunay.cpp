#include "geometry/operators/intrinsic_delaunay.h"

#include "geometry/error.h"
#include "geometry/operators/cotan_laplacian.h"
#include "geometry/operators/triangle_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

namespace ramus::geometry {
namespace {

// Kahan's stable Heron formula: with a ≥ b ≥ c, 4A = √((a+(b+c))(c−(a−b))(c+(a−b))(a+(b−c))); 0
// where round-off breaks the triangle inequality.
double double_area(double a, double b, double c) {
    if (a < b) {
        std::swap(a, b);
    }
    if (b < c) {
        std::swap(b, c);
    }
    if (a < b) {
        std::swap(a, b);
    }
    const double p = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
    return p > 0.0 ? 0.5 * std::sqrt(p) : 0.0;
}

// Candidates from the input Laplacian: ½(cot α + cot β) below ½ of this (in 3D, with the
// operators' needle guard, which the lengths-based test shares).
constexpr double kCandidateMargin = 1e-6;

// A side 3f + k: the edge opposite corner k of face f, seen from f (from corner k+1 to k+2).
constexpr int kNoFace = -1;
constexpr int kManyFaces = -2; // a non-manifold edge's second side: never flipped
constexpr int kNext[3] = {1, 2, 0};
constexpr int kPrev[3] = {2, 0, 1};

// An edge's two sides (kNoFace where it has one): small, because building the edges costs one
// cache miss per side into this array (memory latency dominates that pass).
struct EdgeSides {
    int side[2];
};

struct FlipState {
    const Eigen::MatrixX3d& V;
    int* F; // row-major #F×3 vertices
    int* E; // row-major #F×3 edge opposite each corner
    std::vector<EdgeSides>& edge;
    std::vector<double>& length; // NaN until asked for (then the input's |V_i − V_j|)

    // Lengths are computed on first use: most edges are never looked at.
    double len(int e) {
        double& l = length[e];
        if (std::isnan(l)) {
            const int s = edge[e].side[0];
            l = (V.row(F[3 * (s / 3) + kNext[s % 3]]) - V.row(F[3 * (s / 3) + kPrev[s % 3]]))
                    .norm();
        }
        return l;
    }
    double cot_at(int side) {
        const int* e = E + 3 * (side / 3);
        const int k = side % 3;
        const double l[3] = {len(e[0]), len(e[1]), len(e[2])};
        const double dbl = guarded_double_area_from_lengths(l[0], l[1], l[2]);
        const double li = l[kNext[k]], lj = l[kPrev[k]];
        return (li * li + lj * lj - l[k] * l[k]) / (2.0 * dbl);
    }
    bool flippable(int e) const {
        const EdgeSides& r = edge[e];
        return r.side[1] >= 0 && r.side[0] / 3 != r.side[1] / 3;
    }
    bool non_delaunay(int e) {
        return flippable(e) &&
               cot_at(edge[e].side[0]) + cot_at(edge[e].side[1]) < -kDelaunayTolerance;
    }
    void replace_side(int e, int from, int to) {
        for (int& s : edge[e].side) {
            if (s == from) {
                s = to;
                return;
            }
        }
    }
    // Flips e; returns false (and changes nothing) where the quad is degenerate. The quad:
    // f0 = (v0, v1, v2) with e = v1v2 opposite v0, f1 = (v3, v2, v1) with e opposite v3.
    bool flip(int e, std::array<int, 4>& outer, double& length_change, EdgeFlip& record) {
        const int f0 = edge[e].side[0] / 3, k0 = edge[e].side[0] % 3;
        const int f1 = edge[e].side[1] / 3, k1 = edge[e].side[1] % 3;
        int* F0 = F + 3 * f0;
        int* F1 = F + 3 * f1;
        int* E0 = E + 3 * f0;
        int* E1 = E + 3 * f1;
        const int v0 = F0[k0], v1 = F0[kNext[k0]], v2 = F0[kPrev[k0]], v3 = F1[k1];
        if (F1[kNext[k1]] != v2 || F1[kPrev[k1]] != v1) {
            return false; // the two faces disagree in orientation
        }
        const int ea = E0[kNext[k0]]; // v2v0
        const int eb = E0[kPrev[k0]]; // v0v1
        const int ec = E1[kNext[k1]]; // v1v3
        const int ed = E1[kPrev[k1]]; // v3v2
        for (const int o : {ea, eb, ec, ed}) {
            if (edge[o].side[1] == kManyFaces) {
                return false; // its third side is not tracked: keep its faces as they are
            }
        }
        const std::array<int, 5> ids{e, ea, eb, ec, ed};
        for (int x = 0; x < 5; ++x) {
            for (int y = x + 1; y < 5; ++y) {
                if (ids[x] == ids[y]) {
                    return false; // a quad folded onto itself (Δ-complex corner case)
                }
            }
        }
        // Lay the quad out flat: v1 at the origin, v2 on the +x axis, v0 above, v3 below (a loop
        // or a zero-length edge gives no layout: refused below).
        const double a = len(e);
        const double l01 = len(eb), l02 = len(ea), l13 = len(ec), l23 = len(ed);
        const double x0 = (a * a + l01 * l01 - l02 * l02) / (2.0 * a);
        const double y0 = double_area(a, l01, l02) / a; // height = 2A / base
        const double x3 = (a * a + l13 * l13 - l23 * l23) / (2.0 * a);
        const double y3 = double_area(a, l13, l23) / a;
        const double length = std::hypot(x0 - x3, y0 + y3);
        if (!(length > 0.0) || !std::isfinite(length)) {
            return false;
        }
        // f0 ← (v0, v1, v3), f1 ← (v3, v2, v0); the new e = v3v0 is opposite corner 1 of both.
        replace_side(ec, 3 * f1 + kNext[k1], 3 * f0 + 0);
        replace_side(ea, 3 * f0 + kNext[k0], 3 * f1 + 0);
        replace_side(eb, 3 * f0 + kPrev[k0], 3 * f0 + 2);
        replace_side(ed, 3 * f1 + kPrev[k1], 3 * f1 + 2);
        F0[0] = v0, F0[1] = v1, F0[2] = v3;
        E0[0] = ec, E0[1] = e, E0[2] = eb;
        F1[0] = v3, F1[1] = v2, F1[2] = v0;
        E1[0] = ea, E1[1] = e, E1[2] = ed;
        edge[e].side[0] = 3 * f0 + 1;
        edge[e].side[1] = 3 * f1 + 1;
        length_change = 2.0 * (length - a);
        this->length[e] = length;
        outer = {ea, eb, ec, ed};
        // v0 → v1 → v3 and v0 → v2 → v3.
        record.edge = e;
        record.tail = v0;
        record.head = v3;
        record.path_edge = {eb, ec, ea, ed};
        record.path_from = {v0, v1, v0, v2};
        return true;
    }
};

} // namespace

EdgeOneForm transport_one_form(const IntrinsicTriangulation& T, std::vector<double> input) {
    if (input.size() != T.input_tail.size()) {
        throw InvalidInput("one-form: one value per input edge expected");
    }
    EdgeOneForm w{std::move(input), T.input_tail, T.input_head};
    for (const EdgeFlip& flip : T.flip_log) {
        double sum = 0.0;
        for (int i = 0; i < 4; ++i) {
            sum += w.along(flip.path_edge[i], flip.path_from[i]);
        }
        w.value[static_cast<size_t>(flip.edge)] = 0.5 * sum;
        w.tail[static_cast<size_t>(flip.edge)] = flip.tail;
        w.head[static_cast<size_t>(flip.edge)] = flip.head;
    }
    return w;
}

double guarded_double_area_from_lengths(double a, double b, double c) {
    return std::max(double_area(a, b, c), detail::kNeedleFloor * (a * a + b * b + c * c));
}

Eigen::Vector3d cotangents_from_lengths(const Eigen::Vector3d& l, double dbl) {
    const Eigen::Vector3d sq = l.cwiseAbs2();
    const double total = sq.sum();
    return (Eigen::Vector3d::Constant(total) - 2.0 * sq) / (2.0 * dbl);
}

IntrinsicTriangulation intrinsic_delaunay(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
    CotanLaplacianAssembler L(F, V.rows()); // validates the indices
    L.assemble(V);
    IntrinsicTriangulation T = intrinsic_delaunay(V, F, L);
    // Every length, the input's for the edges no flip looked at.
    for (Eigen::Index f = 0; f < T.F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            double& l = T.edge_length[T.edges(f, k)];
            if (std::isnan(l)) {
                l = (V.row(T.F(f, kNext[k])) - V.row(T.F(f, kPrev[k]))).norm();
            }
        }
    }
    return T;
}

IntrinsicTriangulation intrinsic_delaunay(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                          const CotanLaplacianAssembler& L) {
    const Eigen::Index n = V.rows(), m = F.rows();
    const std::vector<int>& slots = L.edge_slots();
    if (L.matrix().rows() != n || static_cast<Eigen::Index>(slots.size()) != 6 * m) {
        throw InvalidInput("intrinsic Delaunay: the Laplacian does not belong to this mesh");
    }
    IntrinsicTriangulation T;
    T.F = F;
    T.edges.resize(m, 3);
    int* const f = T.F.data();
    int* const E = T.edges.data();
    // Undirected edges: the sides of one edge share the Laplacian entry (min, max) of its end
    // points, so that slot names the edge.
    const Eigen::SparseMatrix<double>& pattern = L.matrix();
    std::vector<int> id_of_slot(static_cast<size_t>(pattern.nonZeros()), -1);
    std::vector<EdgeSides> edge;
    edge.reserve(static_cast<size_t>(3 * m / 2 + 16));
    for (Eigen::Index face = 0; face < m; ++face) {
        for (int k = 0; k < 3; ++k) {
            const int s = static_cast<int>(3 * face + k);
            const int a = f[3 * face + kNext[k]], b = f[3 * face + kPrev[k]];
            const int slot = a < b ? slots[2 * s] : slots[2 * s + 1];
            int id = id_of_slot[slot];
            if (id < 0) {
                id = static_cast<int>(edge.size());
                id_of_slot[slot] = id;
                edge.push_back({{s, kNoFace}});
            } else if (int& second = edge[id].side[1]; second == kNoFace) {
                second = s;
            } else {
                second = kManyFaces; // non-manifold edge
            }
            E[s] = id;
        }
    }
    const int edge_count = static_cast<int>(edge.size());
    T.input_edges = T.edges;
    T.input_tail.resize(static_cast<size_t>(edge_count));
    T.input_head.resize(static_cast<size_t>(edge_count));
    for (int id = 0; id < edge_count; ++id) {
        const int s = edge[id].side[0];
        T.input_tail[id] = f[3 * (s / 3) + kNext[s % 3]];
        T.input_head[id] = f[3 * (s / 3) + kPrev[s % 3]];
    }
    // First candidates: interior entries ½(cot α + cot β) of the input Laplacian below the
    // margin, read in one pass over its upper triangle (the lengths decide at the queue).
    std::vector<int> queue;
    std::vector<char> queued(static_cast<size_t>(edge_count), 0);
    {
        const int* outer = pattern.outerIndexPtr();
        const int* inner = pattern.innerIndexPtr();
        const double* values = pattern.valuePtr();
        for (int c = 0; c < static_cast<int>(n); ++c) {
            for (int k = outer[c]; k < outer[c + 1] && inner[k] < c; ++k) {
                if (values[k] < 0.5 * kCandidateMargin && id_of_slot[k] >= 0 &&
                    !queued[id_of_slot[k]]) {
                    queue.push_back(id_of_slot[k]);
                    queued[id_of_slot[k]] = 1;
                }
            }
        }
    }
    id_of_slot = {};
    T.edge_flipped.assign(static_cast<size_t>(edge_count), 0);
    T.face_changed.assign(static_cast<size_t>(m), 0);
    T.edge_length.assign(static_cast<size_t>(edge_count), std::numeric_limits<double>::quiet_NaN());
    FlipState state{V, f, E, edge, T.edge_length};
    const long max_flips = 64L * edge_count;
    std::array<int, 4> outer{};
    double length_change = 0.0;
    EdgeFlip record;
    while (!queue.empty() && T.flips < max_flips) {
        const int e = queue.back();
        queue.pop_back();
        queued[e] = 0;
        if (!state.non_delaunay(e)) {
            continue;
        }
        const int f0 = edge[e].side[0] / 3, f1 = edge[e].side[1] / 3;
        if (!state.flip(e, outer, length_change, record)) {
            continue;
        }
        T.flip_log.push_back(record);
        ++T.flips;
        T.side_length_change += length_change;
        T.edge_flipped[e] = 1;
        T.face_changed[f0] = T.face_changed[f1] = 1;
        for (int o : outer) {
            if (!queued[o] && state.non_delaunay(o)) {
                queue.push_back(o);
                queued[o] = 1;
            }
        }
    }
    T.boundary.assign(static_cast<size_t>(n), 0);
    for (int e = 0; e < edge_count; ++e) {
        const EdgeSides& r = edge[e];
        if (r.side[1] == kNoFace) {
            const int* c = f + 3 * (r.side[0] / 3);
            T.boundary[c[kNext[r.side[0] % 3]]] = T.boundary[c[kPrev[r.side[0] % 3]]] = 1;
        }
    }
    return T;
}

} // namespace ramus::geometry
