// The U coordinate on tubes with known ends: a bent tube (primitives) and a Y-shaped branching
// tube (tube_tree): U(root) = 0, max U = max G, exactly one local minimum (the root), local maxima
// only at the tube ends.
#include "geometry/error.h"
#include "geometry/operators/cotan_laplacian.h"
#include "geometry/param/u_coordinate.h"
#include "geometry/shapes/primitives.h"
#include "geometry/shapes/tube_tree.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <vector>

namespace ramus::geometry {
namespace {

struct Extrema {
    std::vector<int> minima, maxima;
};

// Vertices whose value is ≤ (≥) every one-ring neighbour's.
Extrema local_extrema(const Mesh& m, const Eigen::VectorXd& U) {
    const Eigen::SparseMatrix<double> L = cotan_laplacian(m.V, m.F);
    Extrema e;
    for (int v = 0; v < L.outerSize(); ++v) {
        bool is_min = true, is_max = true;
        for (Eigen::SparseMatrix<double>::InnerIterator it(L, v); it; ++it) {
            if (it.row() == v) {
                continue;
            }
            is_min = is_min && U[v] <= U[it.row()];
            is_max = is_max && U[v] >= U[it.row()];
        }
        if (is_min) {
            e.minima.push_back(v);
        }
        if (is_max) {
            e.maxima.push_back(v);
        }
    }
    return e;
}

void expect_u_contract(const UResult& r) {
    EXPECT_EQ(r.U[r.source], 0.0);
    EXPECT_NEAR(r.U.maxCoeff(), r.G.maxCoeff(), 1e-9 * r.G.maxCoeff());
    EXPECT_GE(r.U.minCoeff(), -1e-9 * r.G.maxCoeff());
    EXPECT_TRUE(r.U.allFinite());
    for (Eigen::Index f = 0; f < r.Z.rows(); ++f) {
        ASSERT_NEAR(r.Z.row(f).norm(), 1.0, 1e-9);
    }
}

int nearest_vertex(const Mesh& m, const Eigen::Vector3d& p) {
    Eigen::Index best;
    (m.V.rowwise() - p.transpose()).rowwise().squaredNorm().minCoeff(&best);
    return static_cast<int>(best);
}

TEST(UCoordinate, BentTubeSingleMinimumAtRootMaximaAtTheFarEnd) {
    const double r = 0.5;
    for (const bool capped : {true, false}) {
        const Mesh m = make_bent_tube(r, 4.0, 1.5, 0.75 * M_PI, 32, capped, 6);
        // Capped: the start cap centre; open: a vertex of the start ring.
        const int root = capped ? static_cast<int>(m.V.rows()) - 2 : 0;
        const Eigen::Vector3d far_end =
            capped ? Eigen::Vector3d(m.V.row(m.V.rows() - 1)) : Eigen::Vector3d::Zero();
        const UResult res = compute_u(m, root);
        expect_u_contract(res);
        const Extrema e = local_extrema(m, res.U);
        ASSERT_EQ(e.minima.size(), 1u) << (capped ? "capped" : "open");
        EXPECT_EQ(e.minima[0], root);
        ASSERT_FALSE(e.maxima.empty());
        const Eigen::Index side_rings = capped ? 0 : m.V.rows() / 32;
        for (int v : e.maxima) {
            if (capped) {
                EXPECT_LT((Eigen::Vector3d(m.V.row(v)) - far_end).norm(), 2.0 * r) << v;
            } else {
                EXPECT_GE(v, (side_rings - 1) * 32) << "maximum not on the last ring: " << v;
            }
        }
        std::printf("[u] bent tube %s: %zu maxima, U range [0, %.3f], timings ms: geodesic %.1f "
                    "curvature %.1f field %.1f poisson %.1f\n",
                    capped ? "capped" : "open", e.maxima.size(), res.U.maxCoeff(),
                    res.timings.geodesic, res.timings.curvature, res.timings.field,
                    res.timings.poisson);
    }
}

TEST(UCoordinate, YTubeSingleMinimumAtRootMaximaAtTips) {
    TubeTreeOptions opt;
    opt.target_triangles = 20000;
    const TubeTree tree = make_tube_tree(TubeShape::y, opt);
    const Mesh& m = tree.mesh;
    const int root = nearest_vertex(m, tree.root.position);
    const UResult res = compute_u(m, root);
    expect_u_contract(res);
    const Extrema e = local_extrema(m, res.U);
    ASSERT_EQ(e.minima.size(), 1u);
    EXPECT_EQ(e.minima[0], root);
    ASSERT_GE(e.maxima.size(), tree.tips.size());
    std::vector<int> hits(tree.tips.size(), 0);
    for (int v : e.maxima) {
        double best = 1e300;
        size_t which = 0;
        for (size_t t = 0; t < tree.tips.size(); ++t) {
            const double d = (Eigen::Vector3d(m.V.row(v)) - tree.tips[t].position).norm();
            if (d < best) {
                best = d;
                which = t;
            }
        }
        EXPECT_LT(best, 1.5 * tree.tips[which].radius) << "local maximum away from every tip";
        ++hits[which];
    }
    for (size_t t = 0; t < tree.tips.size(); ++t) {
        EXPECT_GE(hits[t], 1) << "no maximum at tip " << t;
    }
    std::printf("[u] Y tube (%ld triangles): %zu maxima, timings ms: geodesic %.1f curvature %.1f "
                "field %.1f poisson %.1f\n",
                static_cast<long>(m.F.rows()), e.maxima.size(), res.timings.geodesic,
                res.timings.curvature, res.timings.field, res.timings.poisson);
}

// What C adds over G (paper Fig. 2): across a bend the geodesic distance from the start grows
// faster on the outer side, while U follows the tube axis, so U is closer to constant on each
// cross-section ring than G.
TEST(UCoordinate, FollowsTheAxisThroughABendBetterThanGeodesicDistance) {
    const int segments = 32;
    const Mesh m = make_bent_tube(0.5, 2.0, 1.0, M_PI, segments, true, 6);
    for (const bool blend : {true, false}) {
        UOptions opt;
        opt.isotropic_blend = blend;
        const UResult res = compute_u(m, static_cast<int>(m.V.rows()) - 2, opt);
        double spread_u = 0.0, spread_g = 0.0;
        int rings = 0;
        for (Eigen::Index j = 0; (j + 1) * segments <= m.V.rows() - 2; ++j) {
            const Eigen::Index first = j * segments;
            if (m.V(first, 0) < 0.2) {
                continue; // only rings on the arc (x > 0) and the second leg
            }
            const auto u = res.U.segment(first, segments), g = res.G.segment(first, segments);
            spread_u += u.maxCoeff() - u.minCoeff();
            spread_g += g.maxCoeff() - g.minCoeff();
            ++rings;
        }
        ASSERT_GT(rings, 10);
        std::printf("[u] bend of 180° (blend %d): mean ring spread U %.3f, G %.3f\n", blend,
                    spread_u / rings, spread_g / rings);
        EXPECT_LT(spread_u, 0.2 * spread_g);
    }
}

TEST(UCoordinate, SolverNewSourceMatchesOneShot) {
    const Mesh m = make_bent_tube(0.5, 3.0, 1.5, M_PI / 2, 24, true, 4);
    const UCoordinateSolver solver(m);
    const UResult a = solver.solve(static_cast<int>(m.V.rows()) - 1);
    const UResult b = compute_u(m, static_cast<int>(m.V.rows()) - 1);
    EXPECT_LT((a.U - b.U).cwiseAbs().maxCoeff(), 1e-9 * b.U.maxCoeff());
    EXPECT_LT((a.G - b.G).cwiseAbs().maxCoeff(), 1e-9 * b.G.maxCoeff());
    EXPECT_THROW((void)solver.solve(-3), InvalidInput);
    EXPECT_THROW((void)compute_u(m, static_cast<int>(m.V.rows())), InvalidInput);
}

// spurious_minima: f = (x − 1)² + (y − 1)² on a grid has one minimum at (1, 1); a second
// vertex dipped below its ring adds one; the sources and non-finite values are skipped.
TEST(UMinimumRepair, SpuriousMinimaAreTheOneRingMinimaOtherThanTheSources) {
    const Mesh m = make_plane_patch(2.0, 2.0, 8, 8);
    const Eigen::SparseMatrix<double> L = cotan_laplacian(m.V, m.F);
    Eigen::VectorXd f(m.V.rows());
    for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
        f[v] = (m.V.row(v).head<2>() - Eigen::RowVector2d(1.0, 1.0)).squaredNorm();
    }
    const int centre = 4 * 9 + 4, dip = 2 * 9 + 6;
    EXPECT_EQ(spurious_minima(L, f, {}), std::vector<int>{centre});
    EXPECT_TRUE(spurious_minima(L, f, {centre}).empty());
    f[dip] = -1.0;
    EXPECT_EQ(spurious_minima(L, f, {centre}), std::vector<int>{dip});
    f[dip] = std::numeric_limits<double>::infinity(); // another component: skipped
    EXPECT_TRUE(spurious_minima(L, f, {centre}).empty());
}

// steer_near_vertices: on two parallel open tubes 0.5 apart, the faces of the first within the
// radius take ĝ exactly, the fade ends at twice the radius, and the second tube (closer than the
// radius in space, but not connected) keeps its field.
TEST(UMinimumRepair, SteerNearVertexTakesTheGradientInsideAConnectedBall) {
    Mesh a = make_cylinder(0.2, 4.0, 16, 40, false);
    const Mesh b = make_cylinder(0.2, 4.0, 16, 40, false);
    const Eigen::Index na = a.V.rows(), fa = a.F.rows();
    Mesh m;
    m.V.resize(2 * na, 3);
    m.V << a.V, b.V.rowwise() + Eigen::RowVector3d(0.5, 0.0, 0.0);
    m.F.resize(2 * fa, 3);
    m.F << a.F, b.F.array() + int(na);
    const Eigen::SparseMatrix<double> L = cotan_laplacian(m.V, m.F);
    Eigen::MatrixX3d Z(m.F.rows(), 3), g(m.F.rows(), 3);
    Z.rowwise() = Eigen::RowVector3d(1.0, 0.0, 0.0);
    g.rowwise() = Eigen::RowVector3d(0.0, 0.0, 2.0);
    const int centre = 20 * 16; // side ring 20 (z = 2) of the first tube, at angle 0 (x = 0.2)
    const double radius = 0.6;
    steer_near_vertices(Z, g, m.V, m.F, L, {centre}, {radius});
    int steered = 0, faded = 0;
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
        double d = std::numeric_limits<double>::infinity();
        for (int k = 0; k < 3; ++k) {
            d = std::min(d, (m.V.row(m.F(f, k)) - m.V.row(centre)).norm());
        }
        ASSERT_NEAR(Z.row(f).norm(), 1.0, 1e-12);
        if (f >= fa || d >= 2.0 * radius) {
            EXPECT_EQ(Z.row(f), Eigen::RowVector3d(1.0, 0.0, 0.0)) << f;
        } else if (d <= radius) {
            EXPECT_NEAR((Z.row(f) - Eigen::RowVector3d(0.0, 0.0, 1.0)).norm(), 0.0, 1e-12) << f;
            ++steered;
        } else {
            ++faded;
        }
    }
    EXPECT_GT(steered, 50);
    EXPECT_GT(faded, 50);
}

// Several centres in one pass give what one centre after the other gives, overlapping balls
// included (the blends of a face shared by two balls are applied in the centres' order).
TEST(UMinimumRepair, SteeringSeveralCentresAtOnceEqualsOneAfterTheOther) {
    const Mesh m = make_cylinder(0.2, 4.0, 16, 40, false);
    const Eigen::SparseMatrix<double> L = cotan_laplacian(m.V, m.F);
    Eigen::MatrixX3d Z(m.F.rows(), 3), g(m.F.rows(), 3);
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
        const double a = 0.01 * static_cast<double>(f);
        Z.row(f) = Eigen::RowVector3d(std::cos(a), std::sin(a), 0.0);
        g.row(f) = Eigen::RowVector3d(0.1 * std::sin(a), 0.0, 1.0 + 0.5 * std::cos(a));
    }
    const std::vector<int> centres{10 * 16, 12 * 16 + 3, 30 * 16 + 8};
    const std::vector<double> radii{0.5, 0.4, 0.3}; // the first two overlap
    Eigen::MatrixX3d together = Z, in_turn = Z;
    steer_near_vertices(together, g, m.V, m.F, L, centres, radii);
    for (size_t i = 0; i < centres.size(); ++i) {
        steer_near_vertices(in_turn, g, m.V, m.F, L, {centres[i]}, {radii[i]});
    }
    EXPECT_EQ(together, in_turn);
    EXPECT_NE(together, Z);
}

} // namespace
} // namespace ramus::geometry
