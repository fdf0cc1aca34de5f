#pragma once
// Combinatorial structure of a triangle list, built once in O(#F + #V): unique edges,
// edge -> faces, vertex -> faces, the ordered one-ring of each vertex, boundary loops and
// connected components. Works on any triangle list (non-manifold and inconsistently oriented
// ones included) so that clean_mesh can use it to find what to repair; faces with a repeated
// vertex index take no part in edges, rings or loops.
#include <Eigen/Core>
#include <span>
#include <vector>

namespace ramus::geometry {

/// #F×3 triangles stored row by row: the three corners of a face share a cache line, which
/// matters for the face-order-free traversals here (2-3× faster than column-major).
using FaceMatrix = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

class Topology {
public:
    /// `F` is #F×3 with indices in [0, vertex_count); vertex_count < 0 means max index + 1.
    /// Throws InvalidInput for an index out of range.
    explicit Topology(const Eigen::MatrixX3i& F, Eigen::Index vertex_count = -1);
    explicit Topology(const FaceMatrix& F, Eigen::Index vertex_count = -1);

    [[nodiscard]] int vertex_count() const { return vertex_count_; }
    /// Whether it is the topology of faces F over `vertex_count` vertices.
    [[nodiscard]] bool describes(const Eigen::MatrixX3i& F, Eigen::Index vertex_count) const;
    [[nodiscard]] int face_count() const { return static_cast<int>(F_.rows()); }
    [[nodiscard]] int edge_count() const { return static_cast<int>(edges_.rows()); }

    /// #E×2 unique undirected edges, row e = (a, b) with a < b.
    [[nodiscard]] const Eigen::MatrixX2i& edges() const { return edges_; }
    /// #F×3: face_edges()(f, k) is the edge from F(f, k) to F(f, (k+1) % 3), or -1 where the
    /// face is degenerate (repeated index).
    [[nodiscard]] const FaceMatrix& face_edges() const { return face_edges_; }
    /// Faces containing edge e, in increasing face order (1 = boundary, 2 = manifold interior,
    /// more = non-manifold).
    [[nodiscard]] std::span<const int> edge_faces(int e) const {
        return span(edge_face_offsets_, edge_faces_, e);
    }
    [[nodiscard]] bool is_boundary_edge(int e) const { return edge_faces(e).size() == 1; }
    [[nodiscard]] bool is_manifold_edge(int e) const { return edge_faces(e).size() <= 2; }
    /// The edge joining a and b, or -1.
    [[nodiscard]] int find_edge(int a, int b) const;

    /// Faces around vertex v; for a manifold vertex in fan order, matching one_ring(v):
    /// face k lies between one_ring(v)[k] and one_ring(v)[(k+1) % ring size].
    [[nodiscard]] std::span<const int> vertex_faces(int v) const {
        return span(vertex_face_offsets_, vertex_faces_, v);
    }
    /// Neighbours of v. For a manifold interior vertex a closed fan (one entry per face); for a
    /// manifold boundary vertex an open fan (faces + 1 entries) starting and ending on the
    /// boundary. Counter-clockwise (in the faces' own winding) where the fan is consistently
    /// oriented. For a non-manifold vertex, the distinct neighbours in no particular order.
    [[nodiscard]] std::span<const int> one_ring(int v) const {
        return span(ring_offsets_, ring_, v);
    }
    /// v has a boundary edge.
    [[nodiscard]] bool is_boundary_vertex(int v) const { return boundary_vertex_[v] != 0; }
    /// v is on no non-manifold edge and its faces form at most one fan.
    [[nodiscard]] bool is_manifold_vertex(int v) const { return fans_[v] <= 1 && !on_nm_edge_[v]; }
    /// Number of fans (face groups joined across manifold edges) around v; 0 when isolated.
    [[nodiscard]] int fan_count(int v) const { return fans_[v]; }

    /// Edges with more than two faces.
    [[nodiscard]] int non_manifold_edge_count() const { return non_manifold_edges_; }
    /// Vertices whose faces form more than one fan while on no non-manifold edge (a "bowtie").
    [[nodiscard]] int non_manifold_vertex_count() const { return non_manifold_vertices_; }
    /// Edges with exactly one face.
    [[nodiscard]] int boundary_edge_count() const { return boundary_edges_; }

    /// Boundary loops as ordered vertex lists, following the winding of the faces along them
    /// (consecutive vertices a, b are the half-edge a -> b of the one face on that edge).
    [[nodiscard]] const std::vector<std::vector<int>>& boundary_loops() const { return loops_; }

    /// Connected components (faces joined by shared vertices).
    [[nodiscard]] int component_count() const { return components_; }
    /// #F component id per face, 0 .. component_count()-1 in order of first face.
    [[nodiscard]] const Eigen::VectorXi& face_components() const { return face_component_; }
    /// #V component id per vertex, -1 for vertices no face uses.
    [[nodiscard]] const Eigen::VectorXi& vertex_components() const { return vertex_component_; }

private:
    static std::span<const int> span(const std::vector<int>& offsets, const std::vector<int>& data,
                                     int i) {
        const auto b = static_cast<std::size_t>(offsets[static_cast<std::size_t>(i)]);
        const auto e = static_cast<std::size_t>(offsets[static_cast<std::size_t>(i) + 1]);
        return {data.data() + b, e - b};
    }
    void build();
    void build_vertex_faces();
    void build_edges();
    void build_rings();
    void build_loops();
    void build_components();

    FaceMatrix F_;
    int vertex_count_ = 0;
    Eigen::MatrixX2i edges_;
    FaceMatrix face_edges_;
    std::vector<int> edge_face_offsets_, edge_faces_;
    std::vector<int> vertex_face_offsets_, vertex_faces_;
    std::vector<int> ring_offsets_, ring_;
    std::vector<char> boundary_vertex_, on_nm_edge_;
    std::vector<int> fans_;
    int non_manifold_edges_ = 0;
    int non_manifold_vertices_ = 0;
    int boundary_edges_ = 0;
    std::vector<std::vector<int>> loops_;
    int components_ = 0;
    Eigen::VectorXi face_component_, vertex_component_;
};

} // namespace ramus::geometry
