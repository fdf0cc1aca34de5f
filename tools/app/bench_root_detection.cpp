#include "tools/app/bench_root_detection.h"

#include "geometry/error.h"
#include "geometry/features/root_detection.h"
#include "geometry/features/u_features.h"
#include "geometry/param/parameterize.h"

#include <chrono>
#include <string>

namespace ramus::app {

nlohmann::json time_root_detection(const geometry::Mesh& cleaned_mesh, const Eigen::VectorXd* u) {
    using Clock = std::chrono::steady_clock;
    auto ms_since = [](Clock::time_point t0) {
        return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    };
    if (u != nullptr && u->size() != cleaned_mesh.V.rows()) {
        throw geometry::InvalidInput("bench root detection: U has " + std::to_string(u->size()) +
                                     " values for " + std::to_string(cleaned_mesh.V.rows()) +
                                     " vertices");
    }
    auto t0 = Clock::now();
    const geometry::RootDetection det = geometry::detect_root(cleaned_mesh);
    const double detect_ms = ms_since(t0);

    nlohmann::json timings = {{"setup", det.timings.setup_ms},
                              {"contraction", det.timings.contraction_ms},
                              {"sphere_test", det.timings.sphere_query_ms},
                              {"clustering", det.timings.clustering_ms},
                              {"curvature", det.timings.curvature_ms},
                              {"endpoints_and_root", detect_ms}};
    Eigen::VectorXd computed;
    if (u == nullptr) {
        if (det.root_vertex < 0) {
            throw geometry::Error("bench root detection: no end-point found");
        }
        t0 = Clock::now();
        geometry::ParameterizeOptions options;
        options.root = det.root_vertex;
        options.features = false;
        computed = geometry::parameterize(cleaned_mesh, options).U;
        timings["u"] = ms_since(t0);
        u = &computed;
    }
    t0 = Clock::now();
    const geometry::UFeatures features = geometry::extract_u_features(cleaned_mesh, *u);
    const double features_ms = ms_since(t0);
    timings["u_features"] = features_ms;
    timings["total"] = detect_ms + features_ms;
    return {{"vertices", cleaned_mesh.V.rows()},
            {"triangles", cleaned_mesh.F.rows()},
            {"endpoints", det.endpoints.size()},
            {"flat_caps", det.flat_caps},
            {"root_vertex", det.root_vertex},
            {"contraction_iterations", det.contraction_iterations},
            {"u_endpoints", features.endpoints.size()},
            {"u_branch_points", features.branch_points.size()},
            {"timings_ms", timings}};
}

} // namespace ramus::app
