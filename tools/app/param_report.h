#pragma once
// The `ramus param` pipeline as the tools run it (shared by `param` and `bench geometry`):
// read_mesh → clean_mesh → per connected component the U pipeline (geometry/param) → fields and
// the JSON report of ../shared/DESIGN.md ("param outputs"). Also the heap settings that make a
// fresh process fast (../shared/SOLVERS.md: page faults cost ~2.7 ms/MiB on these machines).
#include "geometry/mesh/clean.h"
#include "geometry/mesh/mesh.h"
#include "geometry/param/u_coordinate.h"

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace ramus::app {

/// Keeps freed memory in the process (no trimming, large blocks from the heap) and asks for
/// transparent huge pages on the heap, so that the solver's many large temporaries fault in once.
/// Call once, early, before the big allocations. `expected_bytes`: a size to pre-reserve with
/// MADV_HUGEPAGE (0 = only the mallopt settings).
void prepare_heap(std::size_t expected_bytes);

struct ParamRequest {
    std::filesystem::path mesh;
    /// Vertex index in the *input file*, or nullopt for automatic root detection. With several
    /// components, those without the given vertex get a detected root.
    std::optional<long> root;
    geometry::ComponentSelection components = geometry::ComponentSelection::largest;
    geometry::UOptions options;
};

struct ParamTimings {
    double load = 0.0, geodesic = 0.0, curvature = 0.0, field = 0.0, poisson = 0.0;
    double contraction = 0.0, sphere_test = 0.0, root_curvature = 0.0, features = 0.0;
    double total = 0.0;
};

struct ParamResult {
    geometry::Mesh mesh; ///< cleaned; the written mesh
    geometry::CleanReport clean;
    Eigen::VectorXd G, U;               ///< #V (per component from its own root)
    std::vector<std::uint8_t> feature;  ///< #V Feature codes (root = 3)
    std::vector<int> roots;             ///< one per component, cleaned-mesh indices
    std::vector<int> endpoints;         ///< from root detection (components with auto roots)
    std::vector<int> fallback_roots;    ///< roots of components where detection found none
    std::vector<int> feature_endpoints; ///< end-points from U (paper Sec. 4.1)
    std::vector<int> branch_points;     ///< branch points from U
    std::string root_source;            ///< "user" | "auto"
    long boundary_loops = 0;
    ParamTimings timings;
};

/// Runs the pipeline. Throws geometry errors (IoError, InvalidInput, ...) with one-line messages;
/// std::invalid_argument for a root out of range or removed by cleaning.
ParamResult run_param(const ParamRequest& request);

/// The report object of DESIGN.md plus a "cleaning" section (counts of what clean_mesh did).
nlohmann::json param_report_json(const ParamResult& result);

} // namespace ramus::app
