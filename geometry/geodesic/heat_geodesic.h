#pragma once
// Geodesic distance by the heat method (Crane, Weischedel, Wardetzky 2013, "Geodesics in Heat"):
//   1. heat step      (M − tL) u = δ_s,       t = time_factor · h², h = mean edge length
//   2. normalize      X = −∇u / |∇u|           per face
//   3. Poisson        L φ = ∇·X               solved as (−L + εM) φ = −∇·X, ε = 1e-10 / t
//   4. shift          G = φ − φ(s)            so G(source) = 0
// with the cotan Laplacian L (NSD), lumped mass M, per-face gradient and integrated divergence.
//
// Triangulation: with HeatGeodesicOptions::intrinsic_delaunay the heat method runs on the mesh's
// intrinsic Delaunay triangulation
// (geometry/operators/intrinsic_delaunay.h; Fisher et al. 2006, Sharp & Crane; CGAL's
// Heat_method_3 with Intrinsic_Delaunay): the same vertices and surface, edges flipped (from
// edge lengths only) until every interior edge is Delaunay, so the heat step's L has no negative
// edge weights and u does not oscillate on needle and obtuse triangles (coronary_tree_closed,
// smallest angle 0.005°: G from the input triangulation was 32% off with 39 local minima; now
// 4.0% with the 3 the exact distance has there). Steps 1–3 use its cotan Laplacian and lumped
// mass, and X and ∇·X per intrinsic face from the intrinsic lengths (a face no flip touched is
// the input face); h is the mean edge length of the intrinsic triangulation. φ's Poisson matrix
// is the intrinsic one where flips are dense, the input one where they are scattered
// (kIntrinsicPoissonFraction). Only the heat method uses the intrinsic triangulation (unless
// HeatGeodesicOptions::intrinsic_potential, or solve_potential's on_intrinsic, which U's repair
// of a stubborn minimum asks for): every accessor below (faces, gradient basis, face
// areas, mass, laplacian, boundary) and solve_poisson() / solve_potential() — so the curvature,
// the field Z and the Poisson solve for U — are the INPUT mesh's. Boundary edges are never flipped:
// boundary vertices and conditions are the input's.
//
// Meshes with boundary: the heat step is solved with Neumann and with zero-Dirichlet conditions
// and the two are averaged (the paper's recommendation, Sec. 3.2); a source on the boundary,
// and a continuation pass of distance() (its source an isoline far inside), use the Neumann
// solution alone. All factorizations are computed once in the constructor (one
// fill-reducing ordering, on the union of both triangulations' edges, shared by every matrix;
// Eigen's simplicial LDLᵀ or, for fill-heavy meshes, nested dissection and CHOLMOD's supernodal
// LLᵀ — shared_pattern_ldlt.h; independent factorizations run on two threads): each new source
// costs back-substitutions and O(#F) work only.
//
// Preconditions: F indices in range; every vertex in some face (clean_mesh guarantees it).
// Several connected components are allowed: vertices the heat never reaches (other components,
// or beyond double-precision underflow of u) get G = +inf. ε regularizes the singular −L without
// pinning a vertex (pinning would tie the factorization to a source); its relative effect on G
// is about 1e-10·(diameter/h)², negligible below 10^4 edges across.
#include "geometry/geodesic/intrinsic_heat_operators.h"
#include "geometry/geodesic/shared_pattern_ldlt.h"
#include "geometry/mesh/mesh.h"
#include "geometry/operators/cotan_laplacian.h"
#include "geometry/operators/gradient.h"

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

namespace ramus::geometry {

enum class HeatBoundary {
    average,   ///< ½(Neumann + Dirichlet) heat solutions (default; Crane et al. Sec. 3.2)
    neumann,   ///< zero normal derivative (the natural condition of L)
    dirichlet, ///< u = 0 on the boundary
};

/// Scattered flips change the Poisson matrix only around them: where fewer than this fraction of
/// the faces changed (pulmonary_tree_capped 0.34%, cerebral_tree_open 0.07%), φ and U solve with
/// the input L (G's mean error there: 0.629% / 3.20%, intrinsic 0.629% / 3.21%), which the
/// intrinsic heat step's pattern contains anyway. Where flips are dense it must not: on a flat mesh
/// made only of needles G is 69% off with the input L and 2.3% with the intrinsic one. The other
/// real meshes with flips change 4.8–79% of their faces.
inline constexpr double kIntrinsicPoissonFraction = 0.01;

struct HeatGeodesicOptions {
    /// t = time_factor · h² (h = mean edge length of the heat method's triangulation). 1 is the
    /// paper's choice; larger smooths.
    double time_factor = 1.0;
    HeatBoundary boundary = HeatBoundary::average;
    /// Sparse factorization backend (shared_pattern_ldlt.h); automatic picks from the fill.
    LdltBackend backend = LdltBackend::automatic;
    /// Fill-reducing ordering (shared_pattern_ldlt.h); automatic tries nested dissection on
    /// fill-heavy meshes.
    FillOrdering ordering = FillOrdering::automatic;
    /// The heat method on the intrinsic Delaunay triangulation (see above); false = every operator
    /// on the mesh as given.
    bool intrinsic_delaunay = true;
    /// φ's Poisson matrix is the intrinsic triangulation's (its own factorization) where at least
    /// this fraction of the faces changed; below it, the input mesh's L (U's factorization, no
    /// extra cost). See above; 0 = always intrinsic, as CGAL.
    double intrinsic_poisson_fraction = kIntrinsicPoissonFraction;
    /// U's potential (solve_potential, solve_poisson) on φ's intrinsic Poisson matrix too (one
    /// factorization less), Z's line integrals carried through the flips. Off by default: on a
    /// generated binary tree (13% of its faces flipped) U gains a second minimum mid-branch.
    bool intrinsic_potential = false;
    /// Run the (independent) factorizations on two threads; results are identical either way.
    bool parallel = true;
    /// The source set the first solve will use (an automatic root's loop or cap): its Dirichlet
    /// variants are factorized with the others and U's Neumann Poisson matrix only when a vertex
    /// source first needs it (one factorization less for `ramus param`; the first reroot pays
    /// it). Results are the same with or without the hint.
    std::vector<int> source_set;
    /// The source is not known yet (the root is still being detected): only what depends on the
    /// mesh alone is factorized here (the Neumann heat step); what the first source needs (U's
    /// and φ's Neumann Poisson matrices, or a set's Dirichlet variants, and on a mesh with
    /// boundary the Dirichlet heat step unless the source lies on the boundary) is factorized
    /// by that first solve. Results are the same.
    bool defer_source_factorizations = false;
    /// false: the solver serves one distance() (`ramus param`): the heat factorization is
    /// released once that solve's heat passes are done, before φ's Poisson matrix is
    /// factorized, so the two are never held at once (one factorization less at the peak:
    /// ~200 MB at 878k triangles, ~380 MB at 1.3M). A later distance() throws SolverError.
    bool keep_heat_factorization = true;
};

/// Milliseconds spent in the constructor, per stage.
struct HeatGeodesicSetupTimings {
    double operators = 0.0; ///< Laplacian pattern + values, mass, gradient basis, boundary
    double ordering = 0.0;  ///< AMD ordering + permuted pattern (once for all matrices)
    double factorize = 0.0; ///< symbolic + numeric factorization of every matrix
    LdltBackend backend = LdltBackend::simplicial; ///< the backend used
    double factor_nonzeros = 0.0;   ///< entries of L below the diagonal (elimination-tree count)
    bool nested_dissection = false; ///< the ordering is nested dissection (else AMD)
    double intrinsic = 0.0;         ///< of `operators`: intrinsic Delaunay flips and operators
    long flips = 0;                 ///< edge flips to intrinsic Delaunay (0 when off)
};

/// Milliseconds of the last distance() call, per step.
struct HeatGeodesicSolveTimings {
    double heat = 0.0;      ///< heat step back-substitution(s)
    double normalize = 0.0; ///< X = −∇u/|∇u| and ∇·X
    double poisson = 0.0;   ///< Poisson back-substitution and shift
    int passes = 1;         ///< heat passes (more where the heat underflowed; see distance())
};

/// The heat step starts at kHeatPeak · (the smallest source mass) on every source vertex, so u
/// peaks near kHeatPeak instead of near 1/area: u decays like exp(−d/√t) and its usable range is
/// what ends a pass (double precision ends near 1e-308), so starting high doubles a pass's reach,
/// from ~640 to ~1,360 √t (a 2,000-ring tube: 2 passes instead of 4, the same error). The
/// triangular solves of the heat matrix (an M-matrix on the intrinsic Delaunay triangulation) add
/// only non-negative terms, so the far values keep their relative precision.
inline constexpr double kHeatPeak = 1e300;
/// Heat values below this count as unreached (absolute: ~18 orders above double's smallest
/// normal, so the gradient's direction stays exact).
inline constexpr double kReliableHeat = 1e-290;
/// A continuation pass starts from the level set of the previous pass's heat at kPassStart of
/// its usable range in log u (log u falls linearly with the distance: that fraction of the
/// reached distance), and G hands over from the previous pass's to its own linearly up to
/// kPassAdvance (HeatGeodesicSolver::distance).
inline constexpr double kPassStart = 0.7;
inline constexpr double kPassAdvance = 0.8;
/// A continuation pass of a source set's distance solves φ on the set's Dirichlet factor (no
/// Neumann factorization) once its isoline lies this many decay lengths from the set. Beyond
/// the isoline the two solutions differ by a constant plus a harmonic term set by how far φ
/// strays from constant on the set, which decays like exp(−2π·d / P) along a tube whose rim,
/// of length P, is the set; P is taken as (set size) · h, at least a loop's length (for a cap,
/// more than its rim's). At 12 the term is below 1e-5 of that stray.
inline constexpr double kFarFromZeroSet = 12.0;
inline constexpr int kMaxDistancePasses = 64;

class HeatGeodesicSolver {
public:
    /// Builds operators and factorizations for V (#V×3) and F (#F×3). Throws InvalidInput on
    /// an empty mesh, bad indices, non-finite positions or unreferenced vertices; SolverError if a
    /// factorization fails.
    HeatGeodesicSolver(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                       const HeatGeodesicOptions& options = {});
    ~HeatGeodesicSolver();
    HeatGeodesicSolver(HeatGeodesicSolver&&) noexcept;
    HeatGeodesicSolver& operator=(HeatGeodesicSolver&&) noexcept;

    /// Geodesic distance (#V, length units) from vertex `source`; G(source) = 0.
    /// Throws InvalidInput when source is out of range. Not thread-safe (shared scratch).
    /// Where the heat step underflows (beyond ~1,360 mean edges from the source at t = h²), the
    /// distance continues in further passes from a level set of the reached heat (multi-source
    /// heat from the vertices just outside it, plus, per part of the region beyond, the previous
    /// pass's distance there): each costs one more heat, normalize and Poisson step on the same
    /// factorizations.
    [[nodiscard]] Eigen::VectorXd distance(int source) const;
    /// Distance to the nearest of several sources (min over sources is 0). With
    /// `zero_on_sources`, G = 0 on every source: φ's Poisson step takes them as its Dirichlet
    /// set (a numeric refactorization, cached for the last set; the same one solve_potential
    /// uses where φ's and U's matrices agree).
    [[nodiscard]] Eigen::VectorXd distance(const std::vector<int>& sources,
                                           bool zero_on_sources = false) const;

    /// Solves L x = rhs in the least-squares sense for a right-hand side with zero sum (as every
    /// integrated divergence has): x = (−L + εM)⁻¹(−rhs), defined up to a constant the caller
    /// fixes, with U's Poisson matrix (the intrinsic L where poisson_is_intrinsic()).
    [[nodiscard]] Eigen::VectorXd solve_poisson(const Eigen::VectorXd& rhs) const;
    /// The potential of a face field Z (#F×3, in the face planes): the least-squares x of
    /// ∇x = Z over the faces with active[f] (U's Eq. 2, ΔU = ∇·Z). On the input mesh that is
    /// the integrated divergence −Σ A_f ∇φ_a·z_f; on the intrinsic Delaunay triangulation
    /// (poisson_is_intrinsic()) the faces no flip touched are the same, and a flipped face's edge
    /// takes Z's line integral carried through the flips from the input edges
    /// (transport_one_form). Up to a constant, as solve_poisson.
    /// With `zero` (a source set: a boundary loop, a cap) x = 0 there exactly (Dirichlet) and
    /// the least-squares potential elsewhere, on a numeric refactorization of the Poisson matrix
    /// on the kept ordering (~ one factorization; the last set's is cached). Throws InvalidInput
    /// for a vertex out of range.
    /// `on_intrinsic`: on φ's intrinsic Poisson matrix instead (its factorizations, no new one;
    /// only where has_intrinsic_potential()), e.g. where the input mesh's negative cotan
    /// weights break the discrete maximum principle.
    [[nodiscard]] Eigen::VectorXd solve_potential(const Eigen::MatrixX3d& Z,
                                                  const std::vector<char>& active,
                                                  const std::vector<int>& zero = {},
                                                  bool on_intrinsic = false) const;
    /// Frees every factorization, the ordering and the matrices they are made from: the solver
    /// has served its use (parameterize's one-use mode, after U). Operators, masses and the
    /// accessors below stay; a later distance(), solve_poisson() or solve_potential() throws
    /// SolverError. At 1.3M triangles this is ~0.5 GB that outputs and features can reuse.
    void release_factorizations();
    /// Whether U's Poisson matrix is the intrinsic triangulation's (intrinsic_potential).
    [[nodiscard]] bool poisson_is_intrinsic() const { return poisson_intrinsic_; }
    /// Whether solve_potential(..., on_intrinsic = true) differs from the input mesh's: flips
    /// happened and φ's Poisson matrix is the intrinsic one (kIntrinsicPoissonFraction).
    [[nodiscard]] bool has_intrinsic_potential() const {
        return !face_changed_.empty() && (poisson_intrinsic_ || phi_neumann_);
    }

    [[nodiscard]] Eigen::Index vertex_count() const { return mass_.size(); }
    [[nodiscard]] const Eigen::MatrixX3i& faces() const { return F_; }
    /// ∇φ_c per face, see geometry/operators/gradient.h (CompactGradientBasis).
    [[nodiscard]] const CompactGradientBasis& gradient_basis() const { return basis_; }
    /// Face areas (#F) and lumped vertex masses (#V), guarded as in the operators.
    [[nodiscard]] const Eigen::VectorXd& face_areas() const { return areas_; }
    [[nodiscard]] const Eigen::VectorXd& mass() const { return mass_; }
    /// The cotan Laplacian (#V×#V).
    [[nodiscard]] const Eigen::SparseMatrix<double>& laplacian() const { return L_; }
    /// Mean edge length h of the input mesh (over the faces' sides).
    [[nodiscard]] double mean_edge_length() const { return h_; }
    /// t = time_factor · h², h of the heat method's (intrinsic) triangulation.
    [[nodiscard]] double time_step() const { return t_; }
    /// Vertices on a boundary edge (an edge with exactly one face).
    [[nodiscard]] const std::vector<char>& boundary_vertices() const { return boundary_; }
    [[nodiscard]] bool has_boundary() const { return boundary_count_ > 0; }
    [[nodiscard]] const HeatGeodesicSetupTimings& setup_timings() const { return timings_; }
    [[nodiscard]] const HeatGeodesicSolveTimings& last_solve_timings() const {
        return solve_timings_;
    }

private:
    /// `continuation`: a later pass of distance(), Neumann conditions alone where they exist.
    Eigen::VectorXd heat(const std::vector<int>& sources, bool continuation) const;
    /// The normalize and Poisson steps of one pass: φ from the heat u of `sources` (0 at the
    /// nearest source, +inf on other components). `zero_set` (sorted, or null): φ's Poisson
    /// step takes it as its Dirichlet set (the sources' own for a set's distance; the first
    /// pass's for a continuation far from it).
    Eigen::VectorXd distance_from_heat(const Eigen::VectorXd& u, const std::vector<int>& sources,
                                       const std::vector<int>* zero_set) const;

    Eigen::MatrixX3i F_;
    Eigen::SparseMatrix<double> L_;
    CompactGradientBasis basis_;
    Eigen::VectorXd areas_, mass_;
    std::vector<char> boundary_;
    std::vector<int> components_; // per vertex: a representative vertex of its component
    Eigen::Index boundary_count_ = 0;
    double h_ = 0.0, t_ = 0.0;
    HeatGeodesicOptions options_;
    HeatGeodesicSetupTimings timings_;
    mutable HeatGeodesicSolveTimings solve_timings_;
    // The heat method's factors (intrinsic where flips happened) and the one Poisson factor of
    // φ and U (intrinsic where poisson_intrinsic_).
    // poisson_ is U's (solve_poisson, solve_potential) and φ's unless phi_neumann_: φ's own
    // (intrinsic) Neumann matrix, factorized by phi_poisson() where a set hint or deferral left
    // it for the first vertex source.
    bool phi_neumann_ = false;
    mutable std::unique_ptr<SharedPatternLdlt> poisson_phi_;
    [[nodiscard]] const SharedPatternLdlt& phi_poisson() const;
    // Mutable: released by the first solve where !keep_heat_factorization (the constructor
    // makes at least one, so none left means released).
    mutable std::unique_ptr<SharedPatternLdlt> heat_neumann_, heat_dirichlet_;
    // The Dirichlet heat matrix's values while its factorization is deferred (see
    // defer_source_factorizations); heat_dirichlet() factorizes it on first use.
    mutable std::vector<double> heat_dirichlet_values_;
    [[nodiscard]] const SharedPatternLdlt& heat_dirichlet() const;
    mutable std::unique_ptr<SharedPatternLdlt> poisson_; // factorized by poisson() when deferred
    /// U's Neumann Poisson factor (factorized on first use after a source-set hint).
    [[nodiscard]] const SharedPatternLdlt& poisson() const;
    bool poisson_intrinsic_ = false;
    // Intrinsic faces that replace input faces in the normalize step (empty: none changed) and,
    // with intrinsic_potential, the input face slot of each.
    std::vector<char> face_changed_;
    std::vector<IntrinsicFace> intrinsic_faces_;
    std::vector<int> changed_slots_;
    // U's Poisson matrix (values) and the shared ordering, for the Dirichlet variant of a
    // source set (cached for the last set; not thread-safe, as distance()).
    struct DirichletVariant {
        Eigen::SparseMatrix<double> matrix; ///< the Poisson matrix (values) it is made from
        mutable std::unique_ptr<SharedPatternLdlt> factor;
        mutable std::vector<int> set;
    };
    /// The Dirichlet variant for `zero` (sorted, unique) of U's Poisson matrix, or of φ's where
    /// that is its own (`phi`).
    [[nodiscard]] const SharedPatternLdlt& dirichlet_factor(const std::vector<int>& zero,
                                                            bool phi) const;
    std::shared_ptr<const SharedPatternOrdering> ordering_;
    DirichletVariant dirichlet_u_, dirichlet_phi_;
    /// Throws SolverError once release_factorizations() ran (it drops the ordering, which the
    /// constructor always sets).
    void require_factorizations() const;
    // intrinsic_potential: the flip record (input edges and flip_log only) and the positions.
    IntrinsicTriangulation one_form_;
    Eigen::MatrixX3d positions_;
};

/// One-shot: G from `source` on mesh (builds and discards a HeatGeodesicSolver).
Eigen::VectorXd heat_geodesic(const Mesh& mesh, int source,
                              const HeatGeodesicOptions& options = {});

} // namespace ramus::geometry
