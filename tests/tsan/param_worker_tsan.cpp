// ThreadSanitizer run of the viewer's background parameterization (issue 14, item 6): the
// render thread's pattern against tools/app/viewer/ParamWorker — poll progress, stage, busy and
// take_result every "frame" while the worker cleans, detects the root and factorizes; then pick
// new sources faster than they are solved (the latest request wins), and destroy the worker in
// the middle of a solve. Built with -fsanitize=thread (RAMUS_TSAN=ON, tools/tsan.sh); any race
// report fails the run (TSAN_OPTIONS=halt_on_error=1). Exits 0 when every request was answered.
#include "geometry/shapes/tube_tree.h"
#include "tools/app/viewer/param_worker.h"

#include <chrono>
#include <cstdio>
#include <optional>
#include <thread>

int main() {
    using namespace std::chrono_literals;
    ramus::geometry::TubeTreeOptions options;
    options.target_triangles = 20000;
    const ramus::geometry::TubeTree tree =
        ramus::geometry::make_tube_tree(ramus::geometry::TubeShape::binary3, options);
    int results = 0, picked = 0;
    {
        ramus::app::viewer::ParamWorker worker(tree.mesh);
        int frames = 0;
        while (!worker.ready() && !worker.failed() && frames < 20000) {
            (void)worker.progress();
            (void)worker.stage();
            (void)worker.busy();
            if (worker.take_result()) {
                ++results;
            }
            std::this_thread::sleep_for(1ms);
            ++frames;
        }
        if (worker.failed()) {
            std::fprintf(stderr, "param_worker_tsan: setup failed: %s\n", worker.stage().c_str());
            return 1;
        }
        // New sources, several per solve: each request replaces the pending one.
        std::optional<ramus::app::viewer::ParamSnapshot> last;
        for (int i = 0; i < 12; ++i) {
            worker.request_source((i * 997) % int(tree.mesh.V.rows()));
            ++picked;
            std::this_thread::sleep_for(i % 3 == 0 ? 20ms : 1ms);
            if (auto r = worker.take_result()) {
                ++results;
                last = std::move(r);
            }
        }
        for (int frames2 = 0; worker.busy() && frames2 < 20000; ++frames2) {
            if (auto r = worker.take_result()) {
                ++results;
                last = std::move(r);
            }
            std::this_thread::sleep_for(1ms);
        }
        if (auto r = worker.take_result()) {
            ++results;
            last = std::move(r);
        }
        if (!last || last->mesh == nullptr || last->mesh->vertex_fields.count("u") == 0) {
            std::fprintf(stderr, "param_worker_tsan: no result with U\n");
            return 1;
        }
        // Destroyed while a solve runs.
        worker.request_source(1);
    }
    std::printf("param_worker_tsan: %d results for %d picked sources, no race reported\n", results,
                picked);
    return 0;
}
