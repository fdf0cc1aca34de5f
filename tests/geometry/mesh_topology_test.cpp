// Topology on small constructed meshes with known answers.
#include "geometry/error.h"
#include "geometry/mesh/topology.h"
#include "io_test_support.h"

#include <gtest/gtest.h>
#include <set>

namespace ramus::geometry {
namespace {

// Whether face f has the corners (a, b, c) in this cyclic order.
bool has_winding(const Eigen::MatrixX3i& F, int f, int a, int b, int c) {
    for (int k = 0; k < 3; ++k) {
        if (F(f, k) == a && F(f, (k + 1) % 3) == b && F(f, (k + 2) % 3) == c) {
            return true;
        }
    }
    return false;
}

// A (rows+1)×(cols+1) grid of vertices in the plane z = 0, two triangles per cell, CCW from +z.
Eigen::MatrixX3i grid_faces(int rows, int cols) {
    Eigen::MatrixX3i F(2 * rows * cols, 3);
    int f = 0;
    for (int r = 0; r < rows; ++r) {
        for (int c = 0; c < cols; ++c) {
            const int v00 = r * (cols + 1) + c;
            const int v01 = v00 + 1;
            const int v10 = v00 + cols + 1;
            const int v11 = v10 + 1;
            F.row(f++) << v00, v01, v11;
            F.row(f++) << v00, v11, v10;
        }
    }
    return F;
}

TEST(MeshTopology, OctahedronIsClosedAndManifoldWithOrderedRings) {
    const Mesh m = test::octahedron();
    const Topology t(m.F);
    EXPECT_EQ(t.vertex_count(), 6);
    EXPECT_EQ(t.edge_count(), 12);
    EXPECT_EQ(t.vertex_count() - t.edge_count() + t.face_count(), 2); // Euler characteristic
    EXPECT_EQ(t.boundary_edge_count(), 0);
    EXPECT_TRUE(t.boundary_loops().empty());
    EXPECT_EQ(t.non_manifold_edge_count(), 0);
    EXPECT_EQ(t.non_manifold_vertex_count(), 0);
    EXPECT_EQ(t.component_count(), 1);
    for (int e = 0; e < t.edge_count(); ++e) {
        EXPECT_EQ(t.edge_faces(e).size(), 2u);
        EXPECT_LT(t.edges()(e, 0), t.edges()(e, 1));
    }
    for (int v = 0; v < 6; ++v) {
        EXPECT_TRUE(t.is_manifold_vertex(v));
        EXPECT_FALSE(t.is_boundary_vertex(v));
        const auto ring = t.one_ring(v);
        const auto faces = t.vertex_faces(v);
        ASSERT_EQ(ring.size(), 4u);
        ASSERT_EQ(faces.size(), 4u);
        for (std::size_t k = 0; k < 4; ++k) {
            // Face k lies between ring[k] and ring[k+1], counter-clockwise.
            EXPECT_TRUE(has_winding(m.F, faces[k], v, ring[k], ring[(k + 1) % 4]))
                << "vertex " << v << " position " << k;
        }
    }
    EXPECT_EQ(t.find_edge(0, 2), t.find_edge(2, 0));
    EXPECT_GE(t.find_edge(0, 2), 0);
    EXPECT_EQ(t.find_edge(0, 1), -1); // opposite poles
}

TEST(MeshTopology, GridHasOneOrderedBoundaryLoopAndOpenFans) {
    const Eigen::MatrixX3i F = grid_faces(2, 2); // 3×3 vertices, 8 triangles
    const Topology t(F);
    EXPECT_EQ(t.edge_count(), 16);
    EXPECT_EQ(t.boundary_edge_count(), 8);
    ASSERT_EQ(t.boundary_loops().size(), 1u);
    const std::vector<int>& loop = t.boundary_loops()[0];
    ASSERT_EQ(loop.size(), 8u);
    EXPECT_EQ(std::set<int>(loop.begin(), loop.end()), (std::set<int>{0, 1, 2, 3, 5, 6, 7, 8}));
    for (std::size_t i = 0; i < loop.size(); ++i) {
        // Consecutive loop vertices are a half-edge of the boundary face (same winding).
        const int a = loop[i];
        const int b = loop[(i + 1) % loop.size()];
        const int e = t.find_edge(a, b);
        ASSERT_GE(e, 0);
        ASSERT_TRUE(t.is_boundary_edge(e));
        const int f = t.edge_faces(e)[0];
        bool forward = false;
        for (int k = 0; k < 3; ++k) {
            forward = forward || (F(f, k) == a && F(f, (k + 1) % 3) == b);
        }
        EXPECT_TRUE(forward) << a << "->" << b;
    }
    // Centre vertex 4: closed fan of 6; corner 0: open fan with 2 faces -> 3 neighbours.
    EXPECT_FALSE(t.is_boundary_vertex(4));
    EXPECT_EQ(t.one_ring(4).size(), 6u);
    EXPECT_TRUE(t.is_boundary_vertex(0));
    const auto ring0 = t.one_ring(0);
    ASSERT_EQ(ring0.size(), 3u);
    ASSERT_EQ(t.vertex_faces(0).size(), 2u);
    // Open fan: starts and ends on the boundary, counter-clockwise: 1, 4, 3.
    EXPECT_EQ(ring0[0], 1);
    EXPECT_EQ(ring0[1], 4);
    EXPECT_EQ(ring0[2], 3);
    for (std::size_t k = 0; k < 2; ++k) {
        EXPECT_TRUE(has_winding(F, t.vertex_faces(0)[k], 0, ring0[k], ring0[k + 1]));
    }
}

TEST(MeshTopology, BowtieVertexHasTwoFans) {
    Eigen::MatrixX3i F(2, 3);
    F << 0, 1, 2, 0, 3, 4; // two triangles sharing only vertex 0
    const Topology t(F);
    EXPECT_EQ(t.fan_count(0), 2);
    EXPECT_FALSE(t.is_manifold_vertex(0));
    EXPECT_EQ(t.non_manifold_vertex_count(), 1);
    EXPECT_EQ(t.non_manifold_edge_count(), 0);
    EXPECT_EQ(t.component_count(), 1); // joined through the shared vertex
    EXPECT_EQ(t.boundary_loops().size(), 2u);
    EXPECT_EQ(std::set<int>(t.one_ring(0).begin(), t.one_ring(0).end()),
              (std::set<int>{1, 2, 3, 4}));
}

TEST(MeshTopology, FinIsANonManifoldEdge) {
    Eigen::MatrixX3i F(3, 3);
    F << 0, 1, 2, 1, 0, 3, 0, 1, 4; // three triangles on edge (0, 1)
    const Topology t(F);
    EXPECT_EQ(t.non_manifold_edge_count(), 1);
    EXPECT_EQ(t.non_manifold_vertex_count(), 0);
    EXPECT_FALSE(t.is_manifold_vertex(0));
    EXPECT_FALSE(t.is_manifold_edge(t.find_edge(0, 1)));
    EXPECT_EQ(t.edge_faces(t.find_edge(0, 1)).size(), 3u);
    EXPECT_TRUE(t.is_manifold_vertex(2));
}

TEST(MeshTopology, ComponentsAndIsolatedVertices) {
    Eigen::MatrixX3i F(3, 3);
    F << 0, 1, 2, 4, 5, 6, 5, 7, 6; // vertex 3 is unused
    const Topology t(F);
    EXPECT_EQ(t.vertex_count(), 8);
    EXPECT_EQ(t.component_count(), 2);
    EXPECT_EQ(t.face_components()[0], 0);
    EXPECT_EQ(t.face_components()[1], 1);
    EXPECT_EQ(t.face_components()[2], 1);
    EXPECT_EQ(t.vertex_components()[3], -1);
    EXPECT_EQ(t.vertex_components()[7], 1);
    EXPECT_EQ(t.fan_count(3), 0);
    EXPECT_TRUE(t.one_ring(3).empty());
}

TEST(MeshTopology, DegenerateFacesTakeNoPartAndBadIndicesThrow) {
    Eigen::MatrixX3i F(2, 3);
    F << 0, 1, 2, 2, 2, 3;
    const Topology t(F);
    EXPECT_EQ(t.edge_count(), 3);
    EXPECT_EQ(t.face_edges()(1, 0), -1);
    Eigen::MatrixX3i bad(1, 3);
    bad << 0, 1, 7;
    EXPECT_THROW(Topology(bad, 3), InvalidInput);
}

} // namespace
} // namespace ramus::geometry
