// Intrinsic Delaunay flips (geometry/operators/intrinsic_delaunay.h) on flat meshes with needles
// and obtuse triangles, where every intrinsic edge is a straight segment and the exact distance is
// Euclidean: the result is Delaunay on every interior edge, lengths and area are preserved, and
// the heat method on it is far closer to the Euclidean distance than on the input triangulation.
// Also a closed curved mesh, a boundary, and the real needle meshes of ../shared (skipped without).
#include "geometry/error.h"
#include "geometry/geodesic/heat_geodesic.h"
#include "geometry/io/read_mesh.h"
#include "geometry/operators/cotan_laplacian.h"
#include "geometry/operators/intrinsic_delaunay.h"
#include "geometry/operators/mass_matrix.h"
#include "geometry/shapes/primitives.h"
#include "tests/support/shared_data.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <random>
#include <string>
#include <vector>

namespace ramus::geometry {
namespace {

// A planar lattice i·(1, 0) + j·(shear, height), each cell split along its (i,j)–(i+1,j+1)
// diagonal: with a large shear every triangle has an angle near 180° (needles), and most interior
// edges are far from Delaunay.
Mesh sheared_lattice(int nx, int ny, double shear, double height) {
    Mesh m;
    m.V.resize(static_cast<Eigen::Index>(nx + 1) * (ny + 1), 3);
    for (int j = 0; j <= ny; ++j) {
        for (int i = 0; i <= nx; ++i) {
            m.V.row(j * (nx + 1) + i) << i + shear * j, height * j, 0.0;
        }
    }
    m.F.resize(2 * nx * ny, 3);
    int f = 0;
    for (int j = 0; j < ny; ++j) {
        for (int i = 0; i < nx; ++i) {
            const int a = j * (nx + 1) + i, b = a + 1, c = a + nx + 2, d = a + nx + 1;
            m.F.row(f++) << a, b, c;
            m.F.row(f++) << a, c, d;
        }
    }
    return m;
}

// A rectangle [0, nx]×[0, ny·dy] in horizontal strips, each triangulated with needles: bottom
// vertex i joined to top vertex i+shift (fans close the ends). Every diagonal faces an angle near
// 180°, while the boundary edges face small angles (the intrinsic Delaunay triangulation of it is
// a good mesh, unlike a sheared lattice's, whose boundary needles no flip can remove).
Mesh needle_strips(int nx, int ny, int shift, double dy) {
    Mesh m;
    m.V.resize(static_cast<Eigen::Index>(nx + 1) * (ny + 1), 3);
    for (int j = 0; j <= ny; ++j) {
        for (int i = 0; i <= nx; ++i) {
            m.V.row(j * (nx + 1) + i) << i, dy * j, 0.0;
        }
    }
    m.F.resize(2 * nx * ny, 3);
    int f = 0;
    for (int j = 0; j < ny; ++j) {
        auto b = [&](int i) {
            return j * (nx + 1) + i;
        };
        auto t = [&](int i) {
            return (j + 1) * (nx + 1) + i;
        };
        for (int i = 0; i < shift; ++i) {
            m.F.row(f++) << b(0), t(i + 1), t(i);
        }
        for (int i = 0; i + shift < nx; ++i) {
            m.F.row(f++) << b(i), b(i + 1), t(i + shift);
            m.F.row(f++) << b(i + 1), t(i + shift + 1), t(i + shift);
        }
        for (int i = nx - shift; i < nx; ++i) {
            m.F.row(f++) << b(i), b(i + 1), t(nx);
        }
    }
    return m;
}

// A jittered plane patch with some interior vertices pushed to within 1e-4 of the midpoint of
// the segment between two of their neighbours: caps with one angle within ~0.01° of 180°.
Mesh plane_with_needles() {
    Mesh m = make_plane_patch(2.0, 2.0, 24, 24, 0.2, 3);
    std::mt19937 rng(11);
    const int stride = 25;
    for (int j = 2; j < 23; j += 3) {
        for (int i = 2; i < 23; i += 4) {
            const int v = j * stride + i;
            const Eigen::RowVector3d mid = 0.5 * (m.V.row(v - 1) + m.V.row(v + 1));
            const Eigen::RowVector3d up = m.V.row(v + stride) - m.V.row(v - stride);
            m.V.row(v) = mid + 1e-4 * (rng() % 2 ? 1.0 : -1.0) * up;
        }
    }
    return m;
}

struct DelaunayReport {
    long interior = 0;    // edges with two sides
    double worst = -M_PI; // max over interior edges of α + β − π
    long violations = 0;  // α + β > π + 1e-8
    long length_errors = 0;
};

// Angles from the intrinsic lengths only (acos of the law of cosines), paired by edge id.
DelaunayReport check_delaunay(const IntrinsicTriangulation& T) {
    std::vector<double> sum(static_cast<size_t>(T.edge_count()), 0.0);
    std::vector<int> sides(static_cast<size_t>(T.edge_count()), 0);
    for (Eigen::Index f = 0; f < T.F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            const double a = T.length(f, k), b = T.length(f, (k + 1) % 3),
                         c = T.length(f, (k + 2) % 3);
            const double cos_angle = std::clamp((b * b + c * c - a * a) / (2.0 * b * c), -1.0, 1.0);
            sum[T.edges(f, k)] += std::acos(cos_angle);
            ++sides[T.edges(f, k)];
        }
    }
    DelaunayReport r;
    for (Eigen::Index e = 0; e < T.edge_count(); ++e) {
        if (sides[e] == 2) {
            ++r.interior;
            r.worst = std::max(r.worst, sum[e] - M_PI);
            r.violations += sum[e] > M_PI + 1e-8 ? 1 : 0;
        }
    }
    return r;
}

double total_area(const IntrinsicTriangulation& T) {
    double area = 0.0;
    for (Eigen::Index f = 0; f < T.F.rows(); ++f) {
        const double a = T.length(f, 0), b = T.length(f, 1), c = T.length(f, 2);
        const double s = 0.5 * (a + b + c);
        area += std::sqrt(std::max(s * (s - a) * (s - b) * (s - c), 0.0));
    }
    return area;
}

// On a flat mesh every edge, flipped or not, is the straight segment between its end points.
void expect_flat_lengths(const Mesh& m, const IntrinsicTriangulation& T) {
    long unflipped_checked = 0;
    for (Eigen::Index f = 0; f < T.F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            const int i = T.F(f, (k + 1) % 3), j = T.F(f, (k + 2) % 3);
            const double euclid = (m.V.row(i) - m.V.row(j)).norm();
            const int e = T.edges(f, k);
            if (T.edge_flipped[e]) {
                EXPECT_NEAR(T.edge_length[e], euclid, 1e-9 * euclid) << "flipped edge " << e;
            } else {
                // Untouched input edge: exactly the input length.
                EXPECT_EQ(T.edge_length[e], euclid) << "input edge " << e;
                ++unflipped_checked;
            }
        }
    }
    EXPECT_GT(unflipped_checked, 0);
}

// A flat mesh's intrinsic Delaunay triangulation: Delaunay everywhere, straight edges, the
// input's area. Returns the report (for the flip figures the tests print).
DelaunayReport expect_flat_and_delaunay(const Mesh& m, const IntrinsicTriangulation& T) {
    const DelaunayReport r = check_delaunay(T);
    EXPECT_EQ(r.violations, 0);
    expect_flat_lengths(m, T);
    const double area = face_areas(m.V, m.F).sum();
    EXPECT_NEAR(total_area(T), area, 1e-10 * area);
    return r;
}

double mean_relative_error_to_euclidean(const Mesh& m, int source, bool intrinsic) {
    HeatGeodesicOptions opt;
    opt.intrinsic_delaunay = intrinsic;
    const Eigen::VectorXd G = HeatGeodesicSolver(m.V, m.F, opt).distance(source);
    double sum = 0.0, h = 0.0;
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
        h += (m.V.row(m.F(f, 0)) - m.V.row(m.F(f, 1))).norm();
    }
    h /= static_cast<double>(m.F.rows());
    long count = 0;
    for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
        const double exact = (m.V.row(v) - m.V.row(source)).norm();
        if (exact > 2.0 * h) {
            sum += std::abs(G[v] - exact) / exact;
            ++count;
        }
    }
    EXPECT_GT(count, 0);
    return sum / static_cast<double>(std::max(count, 1L));
}

TEST(IntrinsicDelaunay, ShearedLatticeBecomesDelaunayWithStraightEdgesAndTheSameArea) {
    const Mesh m = sheared_lattice(30, 30, 2.6, 0.35);
    const IntrinsicTriangulation T = intrinsic_delaunay(m.V, m.F);
    const DelaunayReport r = check_delaunay(T);
    std::printf("[idt] sheared lattice: %ld flips, %ld interior edges, worst α+β−π %.3g\n", T.flips,
                r.interior, r.worst);
    EXPECT_GT(T.flips, 500);
    EXPECT_EQ(r.violations, 0);
    EXPECT_LE(r.worst, 1e-8);
    expect_flat_lengths(m, T);
    const double area = face_areas(m.V, m.F).sum();
    EXPECT_NEAR(total_area(T), area, 1e-10 * area);
    EXPECT_EQ(T.F.rows(), m.F.rows());
    // The mean length over sides moves by the recorded change (the heat method's h).
    double input_sides = 0.0, intrinsic_sides = 0.0;
    for (Eigen::Index f = 0; f < T.F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            input_sides += (m.V.row(m.F(f, (k + 1) % 3)) - m.V.row(m.F(f, (k + 2) % 3))).norm();
            intrinsic_sides += T.length(f, k);
        }
    }
    EXPECT_LT(T.side_length_change, 0.0); // Delaunay flips shorten edges here
    EXPECT_NEAR(input_sides + T.side_length_change, intrinsic_sides, 1e-9 * intrinsic_sides);
    // From an assembled Laplacian: the same triangulation; only the lengths no flip looked at
    // are left out (NaN).
    CotanLaplacianAssembler L(m.F, m.V.rows());
    L.assemble(m.V);
    const IntrinsicTriangulation S = intrinsic_delaunay(m.V, m.F, L);
    EXPECT_EQ(S.flips, T.flips);
    EXPECT_TRUE(S.F == T.F);
    EXPECT_TRUE(S.edges == T.edges);
    for (Eigen::Index e = 0; e < S.edge_count(); ++e) {
        if (!std::isnan(S.edge_length[e]) || T.edge_flipped[e]) {
            EXPECT_EQ(S.edge_length[e], T.edge_length[e]) << "edge " << e;
        }
    }
    EXPECT_THROW((void)intrinsic_delaunay(m.V, m.F.topRows(10), L), InvalidInput);
}

TEST(IntrinsicDelaunay, NeedlesInAJitteredPlaneAreFlippedAway) {
    const Mesh m = plane_with_needles();
    const IntrinsicTriangulation T = intrinsic_delaunay(m.V, m.F);
    const DelaunayReport r = expect_flat_and_delaunay(m, T);
    std::printf("[idt] jittered plane with needles: %ld flips, worst α+β−π %.3g\n", T.flips,
                r.worst);
    EXPECT_GT(T.flips, 20);
}

TEST(IntrinsicDelaunay, BoundaryEdgesAreNeverFlippedAndADelaunayMeshIsKept) {
    // The sheared lattice's boundary edges are as non-Delaunay as its interior ones would be if
    // they had a second face: none of them may move.
    const Mesh m = sheared_lattice(12, 12, 2.6, 0.35);
    const IntrinsicTriangulation T = intrinsic_delaunay(m.V, m.F);
    std::vector<int> sides(static_cast<size_t>(T.edge_count()), 0);
    for (Eigen::Index f = 0; f < T.F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            ++sides[T.edges(f, k)];
        }
    }
    long boundary = 0;
    for (Eigen::Index e = 0; e < T.edge_count(); ++e) {
        if (sides[e] == 1) {
            ++boundary;
            EXPECT_FALSE(T.edge_flipped[e]) << "boundary edge " << e;
        }
    }
    EXPECT_EQ(boundary, 4 * 12);
    // A regular right-triangle grid is Delaunay (co-circular quads): nothing to flip.
    const Mesh grid = make_plane_patch(1.0, 1.0, 10, 10);
    const IntrinsicTriangulation G = intrinsic_delaunay(grid.V, grid.F);
    EXPECT_EQ(G.flips, 0);
    EXPECT_TRUE(G.F == grid.F);
}

TEST(IntrinsicDelaunay, ClosedCurvedMeshKeepsItsAreaAndEveryVertex) {
    // A torus with long thin cells: non-Delaunay on the inside of the hole.
    const Mesh m = make_torus(3.0, 1.0, 24, 64);
    const IntrinsicTriangulation T = intrinsic_delaunay(m.V, m.F);
    const DelaunayReport r = check_delaunay(T);
    std::printf("[idt] torus 24x64: %ld flips, worst α+β−π %.3g\n", T.flips, r.worst);
    EXPECT_EQ(r.violations, 0);
    EXPECT_EQ(r.interior, T.edge_count()); // closed: every edge has two sides
    const double area = face_areas(m.V, m.F).sum();
    EXPECT_NEAR(total_area(T), area, 1e-10 * area);
    std::vector<char> used(static_cast<size_t>(m.V.rows()), 0);
    for (Eigen::Index f = 0; f < T.F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            used[T.F(f, k)] = 1;
        }
    }
    EXPECT_EQ(std::count(used.begin(), used.end(), 1), m.V.rows());
}

TEST(IntrinsicDelaunay, NeedleStripsBecomeDelaunay) {
    const Mesh m = needle_strips(40, 40, 6, 0.5);
    const IntrinsicTriangulation T = intrinsic_delaunay(m.V, m.F);
    const DelaunayReport r = expect_flat_and_delaunay(m, T);
    std::printf("[idt] needle strips: %ld flips, %ld interior edges, worst α+β−π %.3g\n", T.flips,
                r.interior, r.worst);
    EXPECT_GT(T.flips, 1000);
}

TEST(IntrinsicDelaunay, HeatGeodesicOnAFlatNeedleMeshIsEuclideanOnlyWithIt) {
    // The input cotan Laplacian of the needle strips has strongly negative weights: the heat step
    // oscillates and G is far from the Euclidean distance. On the intrinsic Delaunay
    // triangulation of the same vertices it is as accurate as on a good mesh.
    const Mesh m = needle_strips(40, 40, 6, 0.5);
    const int source = 20 * 41 + 20;
    const double off = mean_relative_error_to_euclidean(m, source, false);
    const double on = mean_relative_error_to_euclidean(m, source, true);
    std::printf("[idt] needle strips G mean relative error: input %.4f, intrinsic Delaunay %.4f\n",
                off, on);
    EXPECT_LT(on, 0.03);
    EXPECT_GT(off, 3.0 * on);
}

TEST(IntrinsicDelaunay, HeatGeodesicEqualsTheSameMethodOnTheRetriangulatedFlatMesh) {
    // A flat intrinsic triangulation is a real one: G with intrinsic_delaunay on the input must be
    // G without it on the re-triangulated mesh (same vertices, T's faces), up to round-off.
    const Mesh m = needle_strips(30, 20, 5, 0.5);
    const IntrinsicTriangulation T = intrinsic_delaunay(m.V, m.F);
    const Eigen::MatrixX3i retriangulated = T.F;
    HeatGeodesicOptions input;
    input.intrinsic_delaunay = false;
    for (const bool intrinsic_poisson : {false, true}) {
        HeatGeodesicOptions opt;
        opt.intrinsic_delaunay = true;
        opt.intrinsic_poisson_fraction = intrinsic_poisson ? 0.0 : 2.0;
        const HeatGeodesicSolver on_input(m.V, m.F, opt);
        const HeatGeodesicSolver on_retriangulated(m.V, retriangulated, input);
        EXPECT_EQ(on_input.setup_timings().flips, T.flips);
        EXPECT_NEAR(on_input.time_step(), on_retriangulated.time_step(), 1e-12);
        const int source = 10 * 31 + 15;
        const Eigen::VectorXd a = on_input.distance(source);
        const Eigen::VectorXd b = on_retriangulated.distance(source);
        if (intrinsic_poisson) {
            EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-9 * b.maxCoeff());
        }
        // U's Poisson solve stays on the input mesh: the same as without the flips.
        EXPECT_FALSE(on_input.poisson_is_intrinsic());
        const Eigen::VectorXd rhs = on_input.laplacian() * a;
        const HeatGeodesicSolver plain(m.V, m.F, input);
        Eigen::VectorXd x = on_input.solve_poisson(rhs), y = plain.solve_poisson(rhs);
        x.array() -= x[0];
        y.array() -= y[0];
        EXPECT_LT((x - y).cwiseAbs().maxCoeff(), 1e-9 * y.cwiseAbs().maxCoeff());
    }
}

TEST(IntrinsicDelaunay, PotentialOfAGradientFieldIsItsFunctionOnBothTriangulations) {
    // Z = ∇f of a linear f: the least-squares potential is f itself, on the input mesh and on
    // the intrinsic one (a flat flipped edge's chord is exact), up to the constant.
    const Mesh m = needle_strips(30, 20, 5, 0.5);
    const Eigen::Vector3d w(0.8, -0.3, 0.0);
    Eigen::MatrixX3d Z(m.F.rows(), 3);
    Z.rowwise() = w.transpose();
    const std::vector<char> active(static_cast<size_t>(m.F.rows()), 1);
    for (const bool intrinsic_poisson : {false, true}) {
        HeatGeodesicOptions opt;
        opt.intrinsic_delaunay = true;
        opt.intrinsic_poisson_fraction = 0.0;
        opt.intrinsic_potential = intrinsic_poisson;
        const HeatGeodesicSolver solver(m.V, m.F, opt);
        ASSERT_EQ(solver.poisson_is_intrinsic(), intrinsic_poisson);
        Eigen::VectorXd x = solver.solve_potential(Z, active);
        const Eigen::VectorXd f = m.V * w;
        x.array() += f[0] - x[0];
        EXPECT_LT((x - f).cwiseAbs().maxCoeff(), 1e-6 * f.cwiseAbs().maxCoeff())
            << (intrinsic_poisson ? "intrinsic" : "input");
    }
    const HeatGeodesicSolver solver(m.V, m.F);
    EXPECT_THROW((void)solver.solve_potential(Z, std::vector<char>(3, 1)), InvalidInput);
}

TEST(IntrinsicDelaunay, RealNeedleMeshesBecomeDelaunay) {
    for (const char* name : {"coronary_tree_closed", "octopus"}) {
        const auto path = test::shared_mesh(std::string(name) + ".ply");
        RAMUS_REQUIRE_SHARED_FILE(path);
        const Mesh m = read_mesh(path);
        const IntrinsicTriangulation T = intrinsic_delaunay(m.V, m.F);
        const DelaunayReport r = check_delaunay(T);
        std::printf("[idt] %s: %ld flips of %ld edges, %ld interior edges not Delaunay, worst "
                    "α+β−π %.3g\n",
                    name, T.flips, static_cast<long>(T.edge_count()), r.violations, r.worst);
        EXPECT_GT(T.flips, 1000);
        EXPECT_EQ(r.violations, 0);
        const double area = face_areas(m.V, m.F).sum();
        EXPECT_NEAR(total_area(T), area, 1e-9 * area);
    }
}

TEST(IntrinsicDelaunay, RejectsOutOfRangeIndices) {
    Mesh m = make_plane_patch(1.0, 1.0, 2, 2);
    m.F(0, 1) = static_cast<int>(m.V.rows());
    EXPECT_THROW((void)intrinsic_delaunay(m.V, m.F), InvalidInput);
}

} // namespace
} // namespace ramus::geometry
