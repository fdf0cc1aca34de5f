#include "tools/app/viewer/param_worker.h"

#include "geometry/features/root_detection.h"
#include "geometry/features/u_features.h"
#include "geometry/mesh/clean.h"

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
        int root = -1;
        if (given_root) {
            Eigen::Index best = 0;
            (mesh->V.rowwise() - *given_root).rowwise().squaredNorm().minCoeff(&best);
            root = static_cast<int>(best);
        } else {
            set_stage("root detection", 0.15f);
            root = geometry::detect_root(*mesh).root_vertex;
            if (root < 0) {
                root = 0;
            }
        }
        if (stop_) {
            return;
        }
        set_stage("factorizing", 0.45f);
        const geometry::UCoordinateSolver solver(*mesh);
        setup_ms_ = ms_since(t0);
        int source = root;
        bool first = true;
        while (!stop_) {
            set_stage(first ? "solving U" : "new source", first ? 0.85f : 1.0f);
            const auto ts = std::chrono::steady_clock::now();
            const geometry::UResult u = solver.solve(source);
            const double solve_ms = ms_since(ts);
            auto shown = std::make_shared<geometry::Mesh>(*mesh);
            shown->vertex_fields["u"] = u.U;
            shown->vertex_fields["geodesic"] = u.G;
            ParamSnapshot snap;
            snap.mesh = shown;
            snap.source = source;
            snap.root = root;
            snap.solve_ms = solve_ms;
            snap.solve_timings = u.timings;
            snap.first = first;
            if (!first) {
                // U first, so the new source shows at once; the features follow.
                std::lock_guard lock(mutex_);
                result_ = snap;
            }
            const auto tf = std::chrono::steady_clock::now();
            const geometry::UFeatures features = geometry::extract_u_features(*shown, u.U);
            snap.endpoints = features.endpoints;
            snap.branch_points = features.branch_points;
            snap.features_ms = ms_since(tf);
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
        }
    } catch (const std::exception& e) {
        std::lock_guard lock(mutex_);
        stage_ = std::string("failed: ") + e.what();
        requested_ = -1;
        failed_ = true;
    }
}

} // namespace ramus::app::viewer
