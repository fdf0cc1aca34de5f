#include "tools/app/repeat_timings.h"

#include <algorithm>
#include <cstdio>
#include <string>

namespace ramus::app {

void print_repeat_timings(const std::vector<frame::RenderedFrame>& frames) {
    if (frames.empty()) {
        return;
    }
    const auto report = [&](const char* what, std::vector<double> values) {
        std::sort(values.begin(), values.end());
        std::fprintf(stderr, "ramus: %-18s median %9.2f ms  min %9.2f ms  (n=%zu)\n", what,
                     values[values.size() / 2], values.front(), values.size());
    };
    std::vector<double> wall;
    for (const frame::RenderedFrame& f : frames) {
        wall.push_back(f.wall_ms);
    }
    report("frame wall", wall);
    for (std::size_t p = 0; p < frames.front().gpu_timings.size(); ++p) {
        std::vector<double> gpu;
        for (const frame::RenderedFrame& f : frames) {
            if (p < f.gpu_timings.size()) {
                gpu.push_back(f.gpu_timings[p].gpu_ms);
            }
        }
        report(("gpu " + frames.front().gpu_timings[p].name).c_str(), gpu);
    }
    std::vector<double> total;
    for (const frame::RenderedFrame& f : frames) {
        double t = 0.0;
        for (const engine::ScopeTiming& s : f.gpu_timings) {
            t += s.gpu_ms;
        }
        total.push_back(t);
    }
    report("gpu passes sum", total);
    std::vector<double> span;
    for (const frame::RenderedFrame& f : frames) {
        span.push_back(f.gpu_ms);
    }
    report("gpu total", span); // the frame: first pass start to last pass end
    std::vector<double> cpu;
    for (const frame::RenderedFrame& f : frames) {
        cpu.push_back(f.cpu_ms);
    }
    report("cpu record+submit", cpu);
}

} // namespace ramus::app
