#include "tools/app/viewer/param_worker.h"

#include "geometry/io/write_mesh.h"
#include "geometry/mesh/clean.h"
#include "geometry/param/parameterize.h"

#include <chrono>
#include <exception>

namespace ramus::app::viewer {
namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace

ParamWorker::ParamWorker(geometry::Mesh mesh)
    : thread_([this, m = std::move(mesh)]() mutable { run(std::move(m)); }) {}

ParamWorker::~ParamWorker() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
}

std::string ParamWorker::stage() const {
    std::lock_guard lock(mutex_);
    return stage_;
}

bool ParamWorker::busy() const {
    std::lock_guard lock(mutex_);
    return (!ready_ && !failed_) || requested_ >= 0;
}

void ParamWorker::set_stage(const char* name, float progress) {
    std::lock_guard lock(mutex_);
    stage_ = name;
    progress_ = progress;
}

void ParamWorker::request_source(int vertex) {
    {
        std::lock_guard lock(mutex_);
        requested_ = vertex;
    }
    wake_.notify_all();
}

std::optional<ParamSnapshot> ParamWorker::take_result() {
    std::lock_guard lock(mutex_);
    std::optional<ParamSnapshot> out = std::move(result_);
    result_.reset();
    return out;
}

void ParamWorker::run(geometry::Mesh input) {
    try {
        const auto t0 = std::chrono::steady_clock::now();
        set_stage("cleaning", 0.05f);
        auto mesh = std::make_shared<geometry::Mesh>(std::move(input));
        // A given root (PARAM.ply feature 3) survives cleaning only by position: remember it.
        std::optional<Eigen::RowVector3d> given_root;
        if (auto it = mesh->vertex_fields.find("feature"); it != mesh->vertex_fields.end()) {
            for (Eigen::Index v = 0; v < it->second.size(); ++v) {
                if (it->second(v) == 3.0) {
                    given_root = mesh->V.row(v);
                    break;
                }
            }
        }
        geometry::clean_mesh(*mesh);
        mesh->vertex_fields.clear();
        if (stop_) {
            return;
        }
        geometry::ParameterizeOptions options;
        if (given_root) {
            Eigen::Index best = 0;
            (mesh->V.rowwise() - *given_root).rowwise().squaredNorm().minCoeff(&best);
            options.root = static_cast<int>(best);
        }
        const auto progress = [&](std::string_view stage, float fraction) {
            set_stage(std::string(stage).c_str(), 0.05f + 0.9f * fraction);
        };
        geometry::Parameterization param = geometry::parameterize(*mesh, options, progress);
        setup_ms_ = ms_since(t0);
        const int root = param.root;
        int source = root;
        bool first = true;
        double solve_ms = param.timings.total - param.timings.features;
        while (!stop_) {
            auto shown = std::make_shared<geometry::Mesh>(*mesh);
            shown->vertex_fields["u"] = param.U;
            shown->vertex_fields["geodesic"] = param.G;
            // The vessel tree of this U (the `branches` style colours by it; the centre lines and
            // nodes are glyphs).
            auto tree = std::make_shared<geometry::VesselTree>(param.vessel_tree(*mesh));
            shown->vertex_fields[geometry::kBranchField] = tree->branch.cast<double>();
            shown->vertex_fields[geometry::kBranchUField] = tree->branch_u;
            ParamSnapshot snap;
            snap.mesh = shown;
            snap.tree = std::move(tree);
            snap.source = source;
            snap.root = root;
            snap.solve_ms = solve_ms;
            snap.solve_timings = {param.timings.geodesic, param.timings.curvature,
                                  param.timings.field, param.timings.poisson, solve_ms};
            snap.first = first;
            if (!first) {
                // U first, so the new source shows at once; the features follow.
                std::lock_guard lock(mutex_);
                result_ = snap;
                param.update_features();
            }
            snap.endpoints = param.feature_endpoints;
            snap.branch_points = param.branch_points;
            snap.features_ms = param.timings.features;
            snap.features = true;
            std::unique_lock lock(mutex_);
            if (!first && result_) {
                result_->endpoints = snap.endpoints; // not taken yet: deliver both at once
                result_->branch_points = snap.branch_points;
                result_->features_ms = snap.features_ms;
                result_->features = true;
            } else {
                result_ = std::move(snap);
            }
            if (requested_ == source) {
                requested_ = -1;
            }
            stage_ = "ready";
            progress_ = 1.0f;
            ready_ = true;
            first = false;
            wake_.wait(lock, [&] { return stop_ || requested_ >= 0; });
            if (stop_) {
                return;
            }
            source = requested_;
            lock.unlock();
            set_stage("new source", 1.0f);
            const auto ts = std::chrono::steady_clock::now();
            param = param.reroot(source, false);
            solve_ms = ms_since(ts);
        }
    } catch (const std::exception& e) {
        std::lock_guard lock(mutex_);
        stage_ = std::string("failed: ") + e.what();
        requested_ = -1;
        failed_ = true;
    }
}

} // namespace ramus::app::viewer
