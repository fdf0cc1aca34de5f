// Non-manifold repair (geometry/mesh/split_non_manifold.h, clean_mesh): constructed cases with
// known answers — a bowtie vertex, a "book" of three faces on one edge, and two closed tubes
// touching along a line (every contact edge on four faces), whose split must give back two closed
// tubes; G on the repaired tube against the exact distance on a cylinder.
#include "geometry/error.h"
#include "geometry/geodesic/heat_geodesic.h"
#include "geometry/mesh/clean.h"
#include "geometry/mesh/split_non_manifold.h"
#include "geometry/mesh/topology.h"
#include "geometry/shapes/primitives.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <numbers>
#include <random>
#include <set>
#include <vector>

namespace ramus::geometry {
namespace {

FaceMatrix faces(std::initializer_list<std::array<int, 3>> rows) {
    FaceMatrix F(static_cast<Eigen::Index>(rows.size()), 3);
    Eigen::Index f = 0;
    for (const auto& r : rows) {
        F.row(f++) << r[0], r[1], r[2];
    }
    return F;
}

TEST(SplitNonManifold, BowtieVertexGetsOneCopyPerFan) {
    const FaceMatrix F = faces({{0, 1, 2}, {0, 3, 4}});
    ASSERT_EQ(Topology(F, 5).non_manifold_vertex_count(), 1);
    const ManifoldSplit s = split_non_manifold(F, 5);
    EXPECT_EQ(s.vertices_split, 1);
    EXPECT_EQ(s.vertices_added, 1);
    ASSERT_EQ(s.origin.size(), 6u);
    EXPECT_EQ(s.origin[5], 0);
    const Topology t(s.F, 6);
    EXPECT_EQ(t.non_manifold_vertex_count(), 0);
    EXPECT_EQ(t.component_count(), 2);
    // Each face keeps its winding; one of them now uses the copy.
    EXPECT_EQ(s.F(0, 0) == 0, s.F(1, 0) == 5);
}

TEST(SplitNonManifold, ThreeFacesOnOneEdgeBecomeThreeSheets) {
    const FaceMatrix F = faces({{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
    ASSERT_EQ(Topology(F, 5).non_manifold_edge_count(), 1);
    const ManifoldSplit s = split_non_manifold(F, 5);
    EXPECT_EQ(s.vertices_split, 2);
    EXPECT_EQ(s.vertices_added, 4); // vertices 0 and 1: three fans each
    const Topology t(s.F, static_cast<Eigen::Index>(s.origin.size()));
    EXPECT_EQ(t.non_manifold_edge_count(), 0);
    EXPECT_EQ(t.component_count(), 3);
}

// Random faces on a few vertices: non-manifold everywhere. The split leaves no edge on three
// faces and no bowtie, and every corner is a copy of its input vertex.
TEST(SplitNonManifold, RandomFaceSetsComeOutManifold) {
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> pick(0, 9);
    long split_any = 0;
    for (int trial = 0; trial < 300; ++trial) {
        std::set<std::array<int, 3>> seen;
        std::vector<std::array<int, 3>> rows;
        while (rows.size() < 24) {
            std::array<int, 3> f{pick(rng), pick(rng), pick(rng)};
            if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) {
                continue;
            }
            std::array<int, 3> key = f;
            std::sort(key.begin(), key.end());
            if (seen.insert(key).second) {
                rows.push_back(f);
            }
        }
        FaceMatrix F(static_cast<Eigen::Index>(rows.size()), 3);
        for (std::size_t i = 0; i < rows.size(); ++i) {
            F.row(static_cast<Eigen::Index>(i)) << rows[i][0], rows[i][1], rows[i][2];
        }
        const ManifoldSplit s = split_non_manifold(F, 10);
        const Topology t(s.F, static_cast<Eigen::Index>(s.origin.size()));
        ASSERT_EQ(s.non_manifold_edges_left, 0) << trial;
        ASSERT_EQ(t.non_manifold_edge_count(), 0) << trial;
        ASSERT_EQ(t.non_manifold_vertex_count(), 0) << trial;
        for (Eigen::Index f = 0; f < F.rows(); ++f) {
            for (int k = 0; k < 3; ++k) {
                ASSERT_EQ(s.origin[static_cast<std::size_t>(s.F(f, k))], F(f, k));
            }
        }
        split_any += s.vertices_added > 0 ? 1 : 0;
    }
    EXPECT_GT(split_any, 250);
}

TEST(SplitNonManifold, AManifoldMeshIsUnchanged) {
    const Mesh m = make_cylinder(1.0, 3.0, 16, 6, true);
    const ManifoldSplit s = split_non_manifold(m.F, m.V.rows());
    EXPECT_EQ(s.vertices_added, 0);
    EXPECT_EQ(s.F, FaceMatrix(m.F));
}

// Two tubes of radius r side by side, touching along the line x = r, y = 0: tube A's vertices at
// angle 0 and tube B's at angle pi coincide there and are welded, so every edge along the line
// has four faces.
Mesh touching_tubes(double r, double height, int segments, int stacks, bool capped) {
    const Mesh a = make_cylinder(r, height, segments, stacks, capped);
    Mesh m;
    m.V.resize(2 * a.V.rows(), 3);
    m.F.resize(2 * a.F.rows(), 3);
    m.V.topRows(a.V.rows()) = a.V;
    m.V.bottomRows(a.V.rows()) = a.V;
    m.V.bottomRows(a.V.rows()).col(0).array() += 2.0 * r;
    m.F.topRows(a.F.rows()) = a.F;
    m.F.bottomRows(a.F.rows()) = a.F.array() + static_cast<int>(a.V.rows());
    return m;
}

TEST(SplitNonManifold, TouchingClosedTubesComeApartClosed) {
    const int segments = 32, stacks = 12;
    Mesh m = touching_tubes(1.0, 4.0, segments, stacks, true);
    CleanOptions options;
    options.components = ComponentSelection::all;
    const CleanReport report = clean_mesh(m, options);
    EXPECT_EQ(report.vertices_welded, stacks + 1); // the contact line
    EXPECT_EQ(report.non_manifold_edges, stacks);
    EXPECT_EQ(report.vertices_split, stacks + 1);
    EXPECT_EQ(report.vertices_added, stacks + 1);
    EXPECT_EQ(report.components, 2);
    // Each tube's two faces at a contact edge pair up again: both tubes are closed.
    EXPECT_EQ(report.boundary_edges, 0);
    const Topology t(m.F, m.V.rows());
    EXPECT_EQ(t.non_manifold_edge_count(), 0);
    EXPECT_EQ(t.non_manifold_vertex_count(), 0);
    // Copies stand for the vertex they were split from and sit where it sits.
    ASSERT_EQ(report.input_vertex.size(), m.V.rows());
    const Mesh input = touching_tubes(1.0, 4.0, segments, stacks, true);
    for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
        const int in = report.input_vertex[v];
        ASSERT_GE(in, 0);
        EXPECT_EQ((m.V.row(v) - input.V.row(in)).norm(), 0.0) << v;
    }
    // Without the split the contact stays non-manifold (the report still counts it).
    Mesh unsplit = touching_tubes(1.0, 4.0, segments, stacks, true);
    options.split_non_manifold = false;
    const CleanReport kept = clean_mesh(unsplit, options);
    EXPECT_EQ(kept.vertices_added, 0);
    EXPECT_EQ(Topology(unsplit.F, unsplit.V.rows()).non_manifold_edge_count(), stacks);
}

TEST(SplitNonManifold, GeodesicOnTheRepairedTubeIsTheCylinderDistance) {
    const double r = 1.0, height = 6.0;
    const int segments = 48, stacks = 48;
    Mesh m = touching_tubes(r, height, segments, stacks, false);
    const CleanReport report = clean_mesh(m); // the largest component: one whole tube
    ASSERT_EQ(report.components, 2);
    ASSERT_EQ(m.V.rows(), segments * (stacks + 1));
    const Topology t(m.F, m.V.rows());
    ASSERT_EQ(t.non_manifold_edge_count(), 0);
    // Source opposite the contact line, half way up.
    int source = -1;
    for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
        if (std::abs(m.V(v, 2) - 0.5 * height) < 1e-9 &&
            (source < 0 || std::abs(m.V(v, 0) - r) > std::abs(m.V(source, 0) - r))) {
            source = static_cast<int>(v);
        }
    }
    ASSERT_GE(source, 0);
    const Eigen::Vector3d centre = m.V.colwise().mean().transpose();
    auto angle = [&](Eigen::Index v) {
        return std::atan2(m.V(v, 1) - centre.y(), m.V(v, 0) - centre.x());
    };
    const Eigen::VectorXd G = HeatGeodesicSolver(m.V, m.F).distance(source);
    double sum = 0.0;
    int count = 0;
    for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
        double dth = std::abs(angle(v) - angle(source));
        dth = std::min(dth, 2.0 * std::numbers::pi - dth);
        const double exact = std::hypot(r * dth, m.V(v, 2) - m.V(source, 2));
        ASSERT_GE(G[v], 0.0) << v;
        if (exact > 0.1 * height) {
            sum += std::abs(G[v] - exact) / exact;
            ++count;
        }
    }
    const double mean = sum / count;
    std::printf("[split] repaired tube: G mean relative error %.4f over %d vertices\n", mean,
                count);
    EXPECT_LT(mean, 0.03);
}

} // namespace
} // namespace ramus::geometry
