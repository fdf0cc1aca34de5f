#pragma once
// Intrinsic Delaunay triangulation (Fisher, Springborn, Bobenko, Schröder 2006, "An algorithm for
// the construction of intrinsic Delaunay triangulations with applications to digital geometry
// processing"; Sharp, Soliman, Crane 2019, "Navigating intrinsic triangulations"): the same
// surface and the same vertices, re-triangulated by edge flips computed from edge lengths only
// (no positions move, nothing is inserted), until every interior edge is Delaunay — its two
// opposite angles sum to at most π, i.e. cot α + cot β ≥ 0. The cotan Laplacian of that
// triangulation has non-negative weights on every interior edge, needles included, which is what
// the heat method needs (geometry/geodesic/heat_geodesic.h); CGAL's Heat_method_3 with
// Intrinsic_Delaunay does the same. (A boundary edge keeps its one opposite angle: if that is
// obtuse, only an inserted vertex would help.)
//
// A flipped edge is the straight segment across the two triangles laid out flat in the plane
// (a geodesic of the polyhedral surface); its length is all that is kept. The result may be a
// Δ-complex (two edges between the same vertices, a face using a vertex twice): edges are
// identified by id, not by their end points. Boundary edges, non-manifold edges, edges whose two
// faces disagree in orientation and zero-length edges are never flipped; nor is an edge whose
// quad has a non-manifold edge or repeats an edge or a face (only possible in Δ-complexes). The
// queue starts with the input's non-Delaunay edges; each flip re-queues its quad's four outer edges
// (typically few flips on good meshes: 370 of 329,334 edges on pulmonary_tree_capped).
#include <Eigen/Core>
#include <array>
#include <vector>

namespace ramus::geometry {

class CotanLaplacianAssembler;

/// Flip while cot α + cot β < −kDelaunayTolerance: a small margin so that round-off on
/// (near-)co-circular quads cannot flip an edge back and forth.
inline constexpr double kDelaunayTolerance = 1e-10;

/// One flip, in order: edge `edge` became tail→head (the quad's v0→v3); a 1-form's value on it is
/// the mean of the two paths around the quad at that moment: path_edge[0..1] (tail→v1→head) and
/// path_edge[2..3] (tail→v2→head), each walked from path_from[i].
struct EdgeFlip {
    int edge = -1, tail = -1, head = -1;
    std::array<int, 4> path_edge{};
    std::array<int, 4> path_from{};
};

struct IntrinsicTriangulation {
    using Faces = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;
    /// #F×3 vertex indices, counter-clockwise as the input (same face count; a face never flipped
    /// keeps its input row exactly).
    Faces F;
    /// #F×3: the id of the edge opposite corner k, in [0, edge_count()).
    Faces edges;
    /// Per edge: its intrinsic length (an input edge keeps |V_i − V_j|). From the overload that
    /// takes the Laplacian, NaN for the input edges no flip looked at (their length is the
    /// input's): most edges are never needed.
    std::vector<double> edge_length;
    /// Per edge: flipped at least once (else it is the input edge between the same vertices).
    std::vector<char> edge_flipped;
    /// Per face: changed by some flip (else F's row and its lengths are the input's).
    std::vector<char> face_changed;
    /// Per vertex: on a boundary edge (an edge with one face; never flipped).
    std::vector<char> boundary;
    /// #F×3: the edge id opposite corner k of each INPUT face (before the flips).
    Faces input_edges;
    /// Per edge: its end points in the input (tail = the first side's corner k+1, head = k+2).
    std::vector<int> input_tail, input_head;
    /// The flips in the order they were made (transport_one_form replays them).
    std::vector<EdgeFlip> flip_log;
    long flips = 0;
    /// Σ over the faces' sides of (intrinsic − input) length: the mean edge length h over sides
    /// (as HeatGeodesicSolver's) changes by side_length_change / (3·#F).
    double side_length_change = 0.0;

    [[nodiscard]] Eigen::Index edge_count() const {
        return static_cast<Eigen::Index>(edge_length.size());
    }
    /// Length of the edge opposite corner k of face f.
    [[nodiscard]] double length(Eigen::Index f, int k) const { return edge_length[edges(f, k)]; }
};

/// Flips the triangulation (V #V×3, F #F×3) to intrinsic Delaunay. Throws InvalidInput on
/// out-of-range indices. The flip count is capped (at 64·#E; never reached on the meshes measured),
/// where it stops with a valid, possibly not fully Delaunay triangulation.
IntrinsicTriangulation intrinsic_delaunay(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);

/// The same from the input's cotan Laplacian, already assembled for V (cotan_laplacian.h): its
/// edge slots name the edges and its values ½(cot α + cot β) give the first non-Delaunay
/// candidates, so only the edges are built — O(#F) with no sorting or matching (the heat
/// method has the assembler anyway). Throws InvalidInput if L is not F's.
IntrinsicTriangulation intrinsic_delaunay(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                          const CotanLaplacianAssembler& L);

/// A 1-form (a value per oriented edge: ∫ z·dl along it) carried from the input edges to the
/// intrinsic ones: `input` holds each edge's value from input_tail to input_head; each flip in
/// flip_log gives the new edge the mean of the two paths around its quad (exact for the
/// differential of a function, i.e. a gradient field). Returns per edge its value and end points
/// (tail → head) in T. Throws InvalidInput on a length mismatch.
struct EdgeOneForm {
    std::vector<double> value;
    std::vector<int> tail, head;
    /// The value from vertex a to b on edge e (−value when e runs b → a).
    [[nodiscard]] double along(int e, int a) const {
        return tail[static_cast<size_t>(e)] == a ? value[static_cast<size_t>(e)]
                                                 : -value[static_cast<size_t>(e)];
    }
};
EdgeOneForm transport_one_form(const IntrinsicTriangulation& T, std::vector<double> input);

/// Doubled area of a triangle with edge lengths a, b, c (Kahan's stable Heron formula, 0 where
/// round-off breaks the triangle inequality), floored by the operators' needle guard
/// (triangle_geometry.h: 1e-6·(a²+b²+c²)), so that intrinsic and extrinsic operators agree.
double guarded_double_area_from_lengths(double a, double b, double c);

/// Cotangents at the three corners of a triangle whose edge opposite corner k has length l[k],
/// with the guarded doubled area `dbl`: cot θ_k = (l_i² + l_j² − l_k²) / (2·dbl).
Eigen::Vector3d cotangents_from_lengths(const Eigen::Vector3d& l, double dbl);

} // namespace ramus::geometry
