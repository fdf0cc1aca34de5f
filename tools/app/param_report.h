#pragma once
// The `ramus param` pipeline as the tools run it (shared by `param`, `render --features auto` and
// `bench geometry`): read_mesh → clean_mesh → geometry::parameterize (the one parameterization:
// roots, G, U, features) → the JSON report of ../shared/DESIGN.md ("param outputs"). The heap
// settings it wants first: geometry/memory/process_heap.h.
#include "geometry/mesh/clean.h"
#include "geometry/mesh/mesh.h"
#include "geometry/param/parameterize.h"

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace ramus::app {

struct ParamRequest {
    std::filesystem::path mesh;
    /// Vertex index in the *input file*, or nullopt for automatic root detection. With several
    /// components, those without the given vertex get a detected root.
    std::optional<long> root;
    geometry::ComponentSelection components = geometry::ComponentSelection::largest;
    geometry::UOptions options;
    /// Threads: 0 = the defaults (factorization and curvature side by side, the sphere test on
    /// every core), N = the sphere test on N, 1 = everything on one (`ramus batch` with as many
    /// jobs as cores: the jobs are the parallelism).
    int threads = 0;
    /// false: the result is used once (no reroot): geometry::ParameterizeOptions::reusable.
    bool reusable = true;
};

struct ParamResult {
    geometry::Mesh mesh; ///< cleaned; the written mesh
    geometry::CleanReport clean;
    geometry::Parameterization param; ///< G, U, roots, features on `mesh`
    geometry::VesselTree tree;        ///< the vessel tree from U (param.vessel_tree)
    double tree_ms = 0.0;
    long boundary_loops = 0;
    double load_ms = 0.0;  ///< read + clean
    double total_ms = 0.0; ///< the whole run
};

/// Runs the pipeline. Throws geometry errors (IoError, InvalidInput, ...) with one-line messages;
/// std::invalid_argument for a root out of range or removed by cleaning.
/// `progress` (optional) gets the stage and the fraction done: reading and cleaning the mesh take
/// the first kLoadShare of it, parameterize the rest.
ParamResult run_param(const ParamRequest& request,
                      const geometry::ParameterizeProgress& progress = {});
inline constexpr float kLoadShare = 0.1f;

/// The report object of DESIGN.md plus a "cleaning" section (counts of what clean_mesh did).
nlohmann::json param_report_json(const ParamResult& result);

} // namespace ramus::app
