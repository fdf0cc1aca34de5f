#pragma once
// The one parameterization of a cleaned mesh (../shared/DESIGN.md, Library): per connected
// component a root (the caller's vertex, else root detection by contraction + sphere test, paper
// Sec. 3, else the one fallback rule below), G and U from it (geometry/param/u_coordinate.h), the
// U features (paper Sec. 4.1) and the critical points of U. `ramus param`, `render`, `view`,
// `demo`, `bench`, the Python module and the tests all call parameterize(); nothing else picks a
// root.
//
// Source: an automatic root on a boundary loop or a flat cap is that whole loop or cap (G from
// all of it, U = 0 on all of it: UCoordinateSolver::solve(set)); any other root is one vertex.
//
// Fallback rule (a component where root detection finds no end-point, e.g. an octopus' eye or a
// closed blob): the vertex farthest from the component's vertex centroid, reported in
// fallback_roots and with root_source "fallback" when it is the primary root.
//
// Primary root (`root`, what the report names): the user's vertex when one is given (its
// component may be any), else the first component's root; root_source and the source fields
// describe it. A reroot makes its vertex the primary root.
//
// The result keeps every component's UCoordinateSolver (its factorizations and curvature), so
// reroot() costs back-substitutions only. The mesh must be cleaned (geometry/mesh/clean.h:
// consistently and outwardly oriented, manifold).
#include "geometry/features/root_detection.h"
#include "geometry/features/u_critical_points.h"
#include "geometry/features/vessel_tree.h"
#include "geometry/io/write_mesh.h" // Feature codes
#include "geometry/mesh/mesh.h"
#include "geometry/param/u_coordinate.h"

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ramus::geometry {

struct ParameterizeOptions {
    /// Source vertex (of the mesh given), or nullopt for automatic root detection. With several
    /// components, those without the given vertex get a detected root.
    std::optional<int> root;
    UOptions u;
    RootDetectionOptions root_detection;
    /// Extract the U features (end-points, branch points) and count U's critical points.
    bool features = true;
    /// false: the parameterization is used once (`ramus param`, `ramus batch`): each component's
    /// heat factorization is released after its one solve (HeatGeodesicOptions::
    /// keep_heat_factorization), which lowers the peak memory by one factorization; reroot()
    /// then throws InvalidInput.
    bool reusable = true;

    /// Sets the threads one parameterization uses: 0 = the defaults (factorization and
    /// curvature side by side, the sphere test on every core), 1 = everything on the calling
    /// thread (for callers whose own jobs fill the cores: `ramus batch`, Dask workers, Python
    /// threads), N = the sphere test on N. Results are the same for every count.
    void use_threads(int threads) {
        u.parallel = threads != 1;
        root_detection.threads = threads;
    }
};

/// Progress: the stage ("root detection", "factorizing", "solving U", "features") and the
/// fraction of the whole work done (0..1). Called on the calling thread.
using ParameterizeProgress = std::function<void(std::string_view stage, float fraction)>;

/// Wall-clock milliseconds, summed over components.
struct ParameterizeTimings {
    double geodesic = 0.0, curvature = 0.0, field = 0.0, poisson = 0.0;
    double contraction = 0.0, sphere_test = 0.0, root_curvature = 0.0, features = 0.0;
    double root_proxy = 0.0; ///< simplifying root detection's proxy (root_detection.h)
    double total = 0.0;
};

class Parameterization {
public:
    Eigen::VectorXd G, U;              ///< #V, per component from its own root
    std::vector<std::uint8_t> feature; ///< #V Feature codes (geometry/io/write_mesh.h)
    std::vector<int> roots;            ///< one per component
    int root = -1;                     ///< the primary root (see above), one of roots
    std::string root_source;           ///< "user" | "auto" | "fallback" (of root)
    /// The heat source of the primary root: "loop" (an automatic root on a boundary
    /// loop: the whole loop), "cap" (on a flat cap: the whole cap) or "vertex" (a user's vertex,
    /// a rounded end, the fallback). U = 0 on all of it.
    std::string source_kind = "vertex";
    std::vector<int> source_set;     ///< the loop's or cap's vertices (empty for a vertex source)
    std::vector<int> endpoints;      ///< root detection's end-points (components with auto roots)
    std::vector<int> fallback_roots; ///< roots chosen by the fallback rule
    /// Triangles of the proxies root detection ran on, summed over components (0: none).
    long root_proxy_triangles = 0;
    std::vector<int> feature_endpoints; ///< end-points from U (paper Sec. 4.1), ascending
    std::vector<int> branch_points;     ///< branch points from U, ascending
    UCriticalPoints critical;           ///< of U, over all components
    ParameterizeTimings timings;

    /// The source's vertex count (1 for a vertex source).
    [[nodiscard]] int source_vertices() const {
        return source_set.empty() ? 1 : static_cast<int>(source_set.size());
    }
    /// U and G from a new source vertex: the vertex's component is solved again on its kept
    /// factorizations (others are unchanged), its features recomputed when `features`. Throws
    /// InvalidInput for a vertex out of range.
    [[nodiscard]] Parameterization reroot(int vertex, bool features = true) const;
    /// Recomputes features, critical points and feature codes from the current U.
    void update_features();
    /// The component a vertex belongs to (0 .. roots.size() - 1).
    [[nodiscard]] int component_of(int vertex) const;
    /// The kept solver of a component (factorizations, curvature; e.g. for its timings).
    [[nodiscard]] const UCoordinateSolver& solver(int component) const;
    /// The vessel tree from the current U (geometry/features/vessel_tree.h) on `mesh`, the mesh
    /// parameterized (its curvature is the solvers'; InvalidInput for another vertex count).
    [[nodiscard]] VesselTree vessel_tree(const Mesh& mesh,
                                         const VesselTreeOptions& options = {}) const;

private:
    friend Parameterization parameterize(const Mesh&, std::shared_ptr<const Topology>,
                                         const ParameterizeOptions&, const ParameterizeProgress&);
    struct Component;
    struct Shared;
    std::shared_ptr<const Shared> shared_; ///< the mesh, its components and their solvers
    bool reusable_ = true;                 ///< ParameterizeOptions::reusable
};

/// The per-vertex outputs of `ramus param --out` (G, U, feature codes, the tree's branch and
/// branch_u) for write_param_mesh.
[[nodiscard]] ParamFields param_fields(const Parameterization& p, const VesselTree& tree);

/// Parameterizes a cleaned mesh. Throws InvalidInput for an empty mesh or a root out of range;
/// solver errors as SolverError.
[[nodiscard]] Parameterization parameterize(const Mesh& mesh,
                                            const ParameterizeOptions& options = {},
                                            const ParameterizeProgress& progress = {});
/// The same with the mesh's Topology at hand (clean_mesh's: CleanOptions::keep_topology), which
/// saves building it (~0.3 s at 1.3M triangles): used where it describes this mesh (else one is
/// built), and let go once the roots are found (its memory then serves the solve).
[[nodiscard]] Parameterization parameterize(const Mesh& mesh,
                                            std::shared_ptr<const Topology> topology,
                                            const ParameterizeOptions& options = {},
                                            const ParameterizeProgress& progress = {});

} // namespace ramus::geometry
