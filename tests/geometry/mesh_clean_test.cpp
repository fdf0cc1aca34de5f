// clean_mesh on constructed cases with known answers.
#include "geometry/error.h"
#include "geometry/mesh/clean.h"
#include "geometry/mesh/topology.h"
#include "io_test_support.h"

#include <Eigen/Geometry>
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace ramus::geometry {
namespace {

double signed_volume(const Mesh& m) {
    double v = 0.0;
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
        const Eigen::Vector3d a = m.V.row(m.F(f, 0));
        const Eigen::Vector3d b = m.V.row(m.F(f, 1));
        const Eigen::Vector3d c = m.V.row(m.F(f, 2));
        v += a.dot(b.cross(c)) / 6.0;
    }
    return v;
}

// Every face as its own three corners, with a jitter well inside the default tolerance.
Mesh soup(const Mesh& m, double jitter) {
    Mesh s;
    s.V.resize(3 * m.F.rows(), 3);
    s.F.resize(m.F.rows(), 3);
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            s.V.row(3 * f + k) = m.V.row(m.F(f, k));
            // A different offset for every corner, so no two corners stay identical.
            s.V(3 * f + k, k) += jitter * (1.0 + 0.01 * static_cast<double>(3 * f + k));
            s.F(f, k) = static_cast<int>(3 * f + k);
        }
    }
    return s;
}

// Open tube: `n` around, `m` rings along z, radius 1, length 2, wound inward.
Mesh inward_tube(int n, int rings) {
    Mesh t;
    t.V.resize(n * rings, 3);
    for (int j = 0; j < rings; ++j) {
        for (int i = 0; i < n; ++i) {
            const double a = 2.0 * std::numbers::pi * i / n;
            t.V.row(j * n + i) << std::cos(a), std::sin(a), 2.0 * j / (rings - 1);
        }
    }
    t.F.resize(2 * n * (rings - 1), 3);
    int f = 0;
    for (int j = 0; j + 1 < rings; ++j) {
        for (int i = 0; i < n; ++i) {
            const int a = j * n + i;
            const int b = j * n + (i + 1) % n;
            const int c = a + n;
            const int d = b + n;
            t.F.row(f++) << a, c, b; // inward (outward would be a, b, d / a, d, c)
            t.F.row(f++) << b, c, d;
        }
    }
    return t;
}

TEST(MeshClean, OutwardOctahedronIsLeftAlone) {
    Mesh m = test::octahedron();
    const Mesh original = m;
    const CleanReport r = clean_mesh(m);
    EXPECT_EQ(m.V, original.V);
    EXPECT_EQ(m.F, original.F);
    EXPECT_EQ(r.vertices_welded, 0);
    EXPECT_EQ(r.faces_flipped, 0);
    EXPECT_EQ(r.flipped_to_outward, 0);
    EXPECT_EQ(r.components, 1);
    EXPECT_EQ(r.boundary_loops, 0);
    EXPECT_NEAR(r.signed_volume, 4.0 / 3.0, 1e-12);
    for (int i = 0; i < 6; ++i) {
        EXPECT_EQ(r.vertex_map[i], i);
    }
    EXPECT_FALSE(r.to_string().empty());
}

TEST(MeshClean, SoupIsWeldedWithinTheRelativeTolerance) {
    const Mesh octa = test::octahedron();
    for (const double scale : {1e-6, 1.0, 1e5}) { // metres, millimetres, micrometres alike
        Mesh s = soup(octa, 1e-9);
        s.V *= scale;
        s.vertex_fields["id"] = Eigen::VectorXd::LinSpaced(24, 0.0, 23.0);
        const CleanReport r = clean_mesh(s);
        EXPECT_EQ(r.vertices_welded, 18) << scale;
        EXPECT_EQ(s.V.rows(), 6);
        EXPECT_EQ(s.F.rows(), 8);
        EXPECT_EQ(r.boundary_loops, 0);
        EXPECT_EQ(r.components, 1);
        EXPECT_NEAR(r.signed_volume, 4.0 / 3.0 * scale * scale * scale,
                    1e-6 * scale * scale * scale);
        // Each output vertex keeps the field of its lowest-index (first) corner.
        ASSERT_EQ(s.vertex_fields.at("id").size(), 6);
        for (int v = 0; v < 6; ++v) {
            EXPECT_EQ(r.vertex_map[static_cast<int>(s.vertex_fields.at("id")[v])], v);
        }
        for (int i = 0; i < 24; ++i) {
            EXPECT_GE(r.vertex_map[i], 0);
        }
    }
}

TEST(MeshClean, WeldingWorksFarFromTheOrigin) {
    Mesh big = test::octahedron();
    big.V *= 1e3; // weld distance 3.5e-4; jitter 1e-5 stays representable at 1e9
    Mesh s = soup(big, 1e-5);
    s.V.rowwise() += Eigen::RowVector3d(1e9, -3e8, 5e7);
    ASSERT_GT((s.V.row(0) - s.V.row(13)).norm(), 0.0); // vertex 0 in faces 0 and 4
    const CleanReport r = clean_mesh(s);
    EXPECT_EQ(r.vertices_welded, 18);
    EXPECT_EQ(s.V.rows(), 6);
    EXPECT_EQ(r.boundary_loops, 0);
}

TEST(MeshClean, ExactWeldingLeavesJitteredCornersApart) {
    Mesh s = soup(test::octahedron(), 1e-9);
    const CleanReport r =
        clean_mesh(s, {.weld_tolerance = 0.0, .components = ComponentSelection::all});
    EXPECT_EQ(r.vertices_welded, 0);
    EXPECT_EQ(r.components, 8);
    EXPECT_EQ(r.boundary_loops, 8);
    Mesh exact = soup(test::octahedron(), 0.0);
    EXPECT_EQ(clean_mesh(exact, {.weld_tolerance = 0.0}).vertices_welded, 18);
}

TEST(MeshClean, DegenerateAndDuplicateTrianglesAreRemoved) {
    Mesh m = test::octahedron();
    m.V.conservativeResize(8, 3);
    m.V.row(6) << 0.5, 0.5, 0.0; // on the segment from vertex 0 to vertex 2
    m.V.row(7) << 0.5, 0.5, 0.0; // a duplicate position, welded onto 6
    m.F.conservativeResize(12, 3);
    m.F.row(8) << 0, 0, 4;  // repeated index
    m.F.row(9) << 0, 6, 2;  // zero area (collinear)
    m.F.row(10) << 2, 4, 0; // same as face 0, rotated
    m.F.row(11) << 4, 1, 2; // face 1 with the opposite winding
    const CleanReport r = clean_mesh(m);
    EXPECT_EQ(r.faces_removed_degenerate, 2);
    EXPECT_EQ(r.faces_removed_duplicate, 2);
    EXPECT_EQ(r.vertices_welded, 1);
    EXPECT_EQ(r.vertices_removed_unreferenced, 1);
    EXPECT_EQ(m.F.rows(), 8);
    EXPECT_EQ(m.V.rows(), 6);
    EXPECT_EQ(r.vertex_map[6], -1);
    EXPECT_EQ(r.vertex_map[7], -1);
    EXPECT_EQ(r.non_manifold_edges, 0);
}

TEST(MeshClean, BowtieVertexIsReported) {
    Mesh m;
    m.V.resize(5, 3);
    m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1, 0;
    m.F.resize(2, 3);
    m.F << 0, 1, 2, 0, 3, 4;
    Mesh kept = m;
    CleanOptions no_split;
    no_split.split_non_manifold = false;
    const CleanReport r = clean_mesh(kept, no_split);
    EXPECT_EQ(r.non_manifold_vertices, 1);
    EXPECT_EQ(r.non_manifold_edges, 0);
    EXPECT_EQ(r.components, 1);
    EXPECT_EQ(r.boundary_loops, 2);
    // Split (the default): two triangles apart, the largest (the first on a tie) kept.
    const CleanReport s = clean_mesh(m);
    EXPECT_EQ(s.non_manifold_vertices, 1);
    EXPECT_EQ(s.vertices_split, 1);
    EXPECT_EQ(s.components, 2);
    EXPECT_EQ(m.F.rows(), 1);
    EXPECT_EQ(s.boundary_loops, 1);
}

TEST(MeshClean, NonManifoldEdgeIsReported) {
    Mesh m = test::octahedron();
    m.V.conservativeResize(7, 3);
    m.V.row(6) << 1.0, 1.0, 1.0;
    m.F.conservativeResize(9, 3);
    m.F.row(8) << 0, 2, 6; // a fin on edge (0, 2), which already has two faces
    Mesh all = m;
    const CleanReport r = clean_mesh(m);
    EXPECT_EQ(r.non_manifold_edges, 1);
    EXPECT_EQ(r.non_manifold_vertices, 0);
    // The fin comes off (vertices 0 and 2 get a copy each); the octahedron stays closed.
    EXPECT_EQ(r.vertices_split, 2);
    EXPECT_EQ(r.vertices_added, 2);
    EXPECT_EQ(r.components, 2);
    EXPECT_EQ(m.F.rows(), 8);
    EXPECT_EQ(r.boundary_edges, 0);
    CleanOptions every;
    every.components = ComponentSelection::all;
    const CleanReport a = clean_mesh(all, every);
    EXPECT_EQ(all.F.rows(), 9);
    EXPECT_EQ(all.V.rows(), 9);
    EXPECT_EQ(a.boundary_edges, 3);
}

TEST(MeshClean, LargestComponentIsKeptUnlessAllAreRequested) {
    Mesh both = test::octahedron();
    both.V.conservativeResize(10, 3);
    both.V.bottomRows(4) << 5, 0, 0, 6, 0, 0, 5, 1, 0, 5, 0, 1; // a tetrahedron
    both.F.conservativeResize(12, 3);
    both.F.bottomRows(4) << 6, 8, 7, 6, 7, 9, 6, 9, 8, 7, 8, 9;
    both.vertex_fields["id"] = Eigen::VectorXd::LinSpaced(10, 0.0, 9.0);

    Mesh largest = both;
    const CleanReport r = clean_mesh(largest);
    EXPECT_EQ(r.components, 2);
    EXPECT_EQ(r.components_kept, 1);
    EXPECT_EQ(r.faces_removed_components, 4);
    EXPECT_EQ(largest.F.rows(), 8);
    EXPECT_EQ(largest.V.rows(), 6);
    EXPECT_EQ(largest.vertex_fields.at("id"), Eigen::VectorXd::LinSpaced(6, 0.0, 5.0));
    for (int i = 6; i < 10; ++i) {
        EXPECT_EQ(r.vertex_map[i], -1);
    }

    Mesh all = both;
    const CleanReport ra = clean_mesh(all, {.components = ComponentSelection::all});
    EXPECT_EQ(ra.components_kept, 2);
    EXPECT_EQ(all.F.rows(), 12);
    EXPECT_EQ(ra.flipped_to_outward, 0);
    EXPECT_NEAR(ra.signed_volume, 4.0 / 3.0 + 1.0 / 6.0, 1e-12);
}

TEST(MeshClean, InwardClosedMeshIsFlippedOutward) {
    Mesh m = test::octahedron();
    const Eigen::MatrixX3i outward = m.F;
    m.F.col(1).swap(m.F.col(2));
    ASSERT_LT(signed_volume(m), 0.0);
    const CleanReport r = clean_mesh(m);
    EXPECT_EQ(r.faces_flipped, 0);
    EXPECT_EQ(r.flipped_to_outward, 1);
    EXPECT_EQ(r.faces_flipped_to_outward, 8);
    EXPECT_EQ(m.F, outward);
    EXPECT_NEAR(signed_volume(m), 4.0 / 3.0, 1e-12);
}

TEST(MeshClean, InconsistentFacesAreMadeConsistent) {
    Mesh m = test::octahedron();
    std::swap(m.F(2, 1), m.F(2, 2));
    std::swap(m.F(5, 1), m.F(5, 2));
    const CleanReport r = clean_mesh(m);
    EXPECT_EQ(r.faces_flipped, 2);
    EXPECT_EQ(r.orientation_conflicts, 0);
    EXPECT_EQ(r.flipped_to_outward, 0);
    EXPECT_EQ(m.F, test::octahedron().F);
}

// keep_topology hands cleaning's Topology over only where it is the output's: an unchanged mesh
// yes; a welded one (a vertex dropped after the Topology was built), one with flipped faces or
// an unreferenced vertex no.
TEST(MeshClean, KeptTopologyIsTheOutputsOrNone) {
    CleanOptions keep;
    keep.keep_topology = true;
    Mesh plain = test::octahedron();
    const CleanReport a = clean_mesh(plain, keep);
    ASSERT_NE(a.topology, nullptr);
    EXPECT_TRUE(a.topology->describes(plain.F, plain.V.rows()));
    EXPECT_EQ(a.topology->edge_count(), Topology(plain.F, plain.V.rows()).edge_count());
    EXPECT_EQ(clean_mesh(plain).topology, nullptr); // not asked
    Mesh welded = test::octahedron();
    welded.V.conservativeResize(welded.V.rows() + 1, 3);
    welded.V.row(welded.V.rows() - 1) = welded.V.row(0);
    welded.F(0, 0) = static_cast<int>(welded.V.rows() - 1); // a duplicate of vertex 0 in use
    const CleanReport b = clean_mesh(welded, keep);
    EXPECT_EQ(b.vertices_welded, 1);
    ASSERT_EQ(welded.V.rows(), 6);
    EXPECT_EQ(b.topology, nullptr); // built over 7 vertices, the welded-away one dropped since
    Mesh flipped = test::octahedron();
    std::swap(flipped.F(2, 1), flipped.F(2, 2));
    const CleanReport c = clean_mesh(flipped, keep);
    EXPECT_EQ(c.faces_flipped, 1);
    EXPECT_EQ(c.topology, nullptr);
    Mesh extra = test::octahedron();
    extra.V.conservativeResize(extra.V.rows() + 1, 3);
    extra.V.row(extra.V.rows() - 1) << 5.0, 5.0, 5.0; // in no triangle
    const CleanReport d = clean_mesh(extra, keep);
    EXPECT_EQ(d.vertices_removed_unreferenced, 1);
    EXPECT_EQ(d.topology, nullptr);
}

TEST(MeshClean, OpenInwardTubeKeepsTwoLoopsAndTurnsOutward) {
    Mesh m = inward_tube(16, 5);
    const CleanReport r = clean_mesh(m);
    EXPECT_EQ(r.boundary_loops, 2);
    EXPECT_EQ(r.boundary_edges, 32);
    EXPECT_EQ(r.components, 1);
    EXPECT_EQ(r.flipped_to_outward, 1);
    EXPECT_EQ(r.faces_flipped_to_outward, m.F.rows());
    // Closed by centroid fans, the volume is the prism over the 16-gon: 16/2·sin(2π/16)·2.
    EXPECT_NEAR(r.signed_volume, 16.0 * std::sin(2.0 * std::numbers::pi / 16.0), 1e-9);
    // Outward: the normal of every face points away from the axis.
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
        const Eigen::Vector3d a = m.V.row(m.F(f, 0));
        const Eigen::Vector3d b = m.V.row(m.F(f, 1));
        const Eigen::Vector3d c = m.V.row(m.F(f, 2));
        Eigen::Vector3d centre = (a + b + c) / 3.0;
        centre.z() = 0.0;
        EXPECT_GT((b - a).cross(c - a).dot(centre), 0.0);
    }
}

TEST(MeshClean, MobiusStripReportsAnOrientationConflict) {
    const int n = 12;
    Mesh m;
    m.V.resize(2 * n, 3);
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * std::numbers::pi * i / n;
        const double w = 0.3 * std::cos(a / 2.0);
        const double h = 0.3 * std::sin(a / 2.0);
        m.V.row(2 * i) << (1 + w) * std::cos(a), (1 + w) * std::sin(a), h;
        m.V.row(2 * i + 1) << (1 - w) * std::cos(a), (1 - w) * std::sin(a), -h;
    }
    m.F.resize(2 * n, 3);
    for (int i = 0; i < n; ++i) {
        int a = 2 * i, b = 2 * i + 1;
        int c = 2 * ((i + 1) % n), d = c + 1;
        if (i == n - 1) {
            std::swap(c, d); // the half twist
        }
        m.F.row(2 * i) << a, b, c;
        m.F.row(2 * i + 1) << b, d, c;
    }
    const CleanReport r = clean_mesh(m);
    EXPECT_GE(r.orientation_conflicts, 1);
    EXPECT_EQ(r.boundary_loops, 1); // a Möbius strip has a single boundary curve
}

TEST(MeshClean, NothingUsableIsATopologyError) {
    Mesh m;
    m.V.resize(3, 3);
    m.V << 0, 0, 0, 1, 0, 0, 2, 0, 0; // collinear: no area at all is bad input
    m.F.resize(1, 3);
    m.F << 0, 1, 2;
    EXPECT_THROW(clean_mesh(m), InvalidInput);
    m.V(2, 1) = 1e-14; // some area, but below the degenerate tolerance: nothing survives
    EXPECT_THROW(clean_mesh(m), TopologyError);
    Mesh nan = test::octahedron();
    nan.V(2, 1) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(clean_mesh(nan), InvalidInput);
}

} // namespace
} // namespace ramus::geometry
