#pragma once
// The viewer's background parameterization: on its own thread it cleans the mesh (largest
// component, outward orientation) and runs geometry::parameterize (root detection unless the
// file's feature = 3 vertex of a PARAM.ply names one; factorizations kept; U; U features).
// Afterwards it waits for new sources (picked vertices): each costs Parameterization::reroot
// (back-substitutions), then the features.
// The render thread polls take_result(); all Vulkan work stays on the render thread.
#include "geometry/features/vessel_tree.h"
#include "geometry/mesh/mesh.h"
#include "geometry/param/u_coordinate.h"

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace ramus::app::viewer {

struct ParamSnapshot {
    /// The cleaned mesh (vertex indices below refer to it) with "u" and "geodesic" fields.
    std::shared_ptr<const geometry::Mesh> mesh;
    /// The vessel tree of this U (geometry/features/vessel_tree.h): centre lines and nodes.
    std::shared_ptr<const geometry::VesselTree> tree;
    int source = -1;
    std::vector<int> endpoints;       ///< U features (paper 4.1)
    std::vector<int> branch_points;   ///< U features
    int root = -1;                    ///< detected (or given) root of the mesh
    double solve_ms = 0.0;            ///< UCoordinateSolver::solve of this source
    geometry::UTimings solve_timings; ///< its stages
    double features_ms = 0.0;
    bool first = false;    ///< the first result (after setup), not a picked source
    bool features = false; ///< endpoints/branch_points filled (a picked source's U comes first)
};

class ParamWorker {
public:
    explicit ParamWorker(geometry::Mesh mesh);
    ~ParamWorker(); ///< stops the thread (an unfinished setup runs to its end first)
    ParamWorker(const ParamWorker&) = delete;
    ParamWorker& operator=(const ParamWorker&) = delete;

    /// 0..1 and the current stage's name ("cleaning", ..., "ready", "failed: ...").
    float progress() const noexcept { return progress_.load(); }
    std::string stage() const;
    bool ready() const noexcept { return ready_.load(); }
    bool failed() const noexcept { return failed_.load(); }
    /// True while setup runs or a requested source is being solved.
    bool busy() const;
    /// Setup time (clean + root + solver) in ms, once ready.
    double setup_ms() const noexcept { return setup_ms_.load(); }

    /// Asks for U from `vertex` of the snapshot mesh (the latest request wins).
    void request_source(int vertex);
    /// The newest finished result, once.
    std::optional<ParamSnapshot> take_result();

private:
    void run(geometry::Mesh mesh);
    void set_stage(const char* name, float progress);

    std::atomic<float> progress_{0.0f};
    std::atomic<bool> ready_{false}, failed_{false}, stop_{false};
    std::atomic<double> setup_ms_{0.0};
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::string stage_ = "starting";
    int requested_ = -1;
    std::optional<ParamSnapshot> result_;
    std::thread thread_;
};

} // namespace ramus::app::viewer
