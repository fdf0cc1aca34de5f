#pragma once
// The U coordinate of the paper (Sec. 3, "Object-space: U"; Lichtenberg & Lawonn):
//   G  heat-method geodesic distance from the source (geometry/geodesic/heat_geodesic.h)
//   C  per-face minimal-curvature direction (Rusinkiewicz 2004, geometry/curvature)
//   Z  Eq. (1) oriented by ∇G, smoothed in the dual graph (geometry/param/direction_field.h)
//   U  least-squares solution of ΔU = ∇·Z (Eq. 2) — the normal equations of min ‖∇U − Z‖² —
//      with U(source) = 0, then scaled so that max U = max G (the paper's rescale to [0, max G]).
// UCoordinateSolver keeps every factorization, C, the operators and the adjacency, so a new
// source costs three back-substitutions (four on meshes with boundary: Neumann and Dirichlet heat)
// plus O(iterations · n) field work. The mesh must be oriented consistently and outward
// (clean_mesh does it): the sign of the curvature decides which principal direction is minimal.
// Vertices in other connected components than the source get G = U = +inf.
#include "geometry/geodesic/heat_geodesic.h"
#include "geometry/mesh/mesh.h"
#include "geometry/param/direction_field.h"

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

namespace ramus::geometry {

struct UOptions {
    HeatGeodesicOptions heat;
    int smoothing_iterations = kDefaultFieldSmoothingIterations;
    /// Blend C towards ∇G where the curvature is isotropic or C's sign is unclear, orient the
    /// smoothed field again and make it radial around the source (direction_field.h; extensions
    /// of the paper against U's spurious minima). false = the paper's Eq. (1) exactly.
    bool isotropic_blend = true;
    /// Factorize and estimate curvature on two threads (the stages are independent).
    bool parallel = true;
    /// The mesh's boundary loops where the caller has them (Topology::boundary_loops() of
    /// exactly this mesh: parameterize passes its own), so the solver builds no Topology for its
    /// rims; found by the solver when unset.
    std::optional<std::vector<std::vector<int>>> boundary_loops;
};

/// Wall-clock milliseconds per stage. In the one-shot compute_u (or a solver's first solve) the
/// geodesic stage includes building and factorizing the operators; with `parallel` the curvature
/// stage overlaps the factorization (its time is then measured on its own thread).
struct UTimings {
    double geodesic = 0.0;  ///< operators, factorizations, heat + Poisson solves for G
    double curvature = 0.0; ///< Rusinkiewicz tensors and per-face C
    double field = 0.0;     ///< Eq. (1), smoothing, lifting
    double poisson = 0.0;   ///< ∇·Z, the solve of Eq. (2), shift and rescale
    double total = 0.0;     ///< wall clock of the whole call
};

struct UResult {
    int source = -1;             ///< the source vertex (a set's first vertex)
    std::vector<int> source_set; ///< the source set (empty for one vertex)
    Eigen::VectorXd G;           ///< #V geodesic distance from the source
    Eigen::VectorXd U;           ///< #V, U(source) = 0, max U = max G
    /// #F×3 minimal-curvature directions (unoriented); compute_u fills it, UCoordinateSolver::solve
    /// leaves it empty (the solver's min_curvature_directions() holds it, without a copy).
    Eigen::MatrixX3d C;
    Eigen::MatrixX3d Z; ///< #F×3 the smoothed unit field whose potential is U
    UTimings timings;
};

class UCoordinateSolver {
public:
    /// Builds operators, factorizations and curvature once. Throws InvalidInput / SolverError.
    explicit UCoordinateSolver(const Mesh& mesh, const UOptions& options = {});
    ~UCoordinateSolver();

    /// U for `source` (back-substitutions + O(n)). Throws InvalidInput if out of range.
    [[nodiscard]] UResult solve(int source) const;
    /// U from a source set (a boundary loop or a cap, ../shared/DESIGN.md "source"): G from all
    /// of it, U = 0 on all of it (HeatGeodesicSolver::solve_potential's Dirichlet variant: one
    /// numeric refactorization per new set). One vertex is solve(int). Throws InvalidInput for
    /// an empty set or a vertex out of range.
    [[nodiscard]] UResult solve(const std::vector<int>& sources) const;

    /// Frees the geodesic solver's factorizations once no further solve will come
    /// (HeatGeodesicSolver::release_factorizations); a later solve throws SolverError.
    void release_factorizations() { heat_->release_factorizations(); }

    /// Time the constructor spent: geodesic = operators + factorizations, curvature = C.
    [[nodiscard]] const UTimings& setup_timings() const { return setup_; }
    [[nodiscard]] const HeatGeodesicSolver& geodesic() const { return *heat_; }
    [[nodiscard]] const Eigen::MatrixX3d& min_curvature_directions() const { return C_; }
    [[nodiscard]] const Eigen::VectorXd& mean_curvature() const { return mean_curvature_; }
    /// Per vertex max(|κ_min|, |κ_max|) (1/r on a tube): the tube size extract_u_features takes.
    [[nodiscard]] const Eigen::VectorXd& principal_curvature() const {
        return principal_curvature_;
    }

private:
    /// steer_to_source's radius for a source with distance G (direction_field.h).
    [[nodiscard]] double source_zone_radius(const Eigen::VectorXd& G, int source) const;
    /// The vessel radius at vertex v (1/κ over its one-ring), within [kSourceZoneEdges edges,
    /// kSourceZoneMaxFraction·max_g]: steer_near_vertices' radius for a minimum at v.
    [[nodiscard]] double local_vessel_radius(int v, double max_g) const;

    Eigen::MatrixX3d V_;
    UOptions options_;
    double diagonal_ = 0.0; ///< bounding-box diagonal
    std::unique_ptr<HeatGeodesicSolver> heat_;
    Eigen::MatrixX3d C_, vertex_normals_;
    Eigen::VectorXd anisotropy_;
    Eigen::VectorXd mean_curvature_;
    Eigen::VectorXd principal_curvature_; ///< per vertex max(|κ_min|, |κ_max|): 1/r on a tube
    std::vector<int> vertex_loop_; ///< per vertex its boundary loop's id, −1 inside (empty: closed)
    std::vector<int> rim_loop_;    ///< per face the loop of a rim vertex of it, else −1
    UTimings setup_;
};

/// One-shot U from `source`; timings cover the whole pipeline (setup included).
UResult compute_u(const Mesh& mesh, int source, const UOptions& options = {});

} // namespace ramus::geometry
