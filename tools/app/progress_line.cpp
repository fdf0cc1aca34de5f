#include "tools/app/progress_line.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unistd.h>

namespace ramus::app {

bool stderr_is_terminal() {
    return isatty(STDERR_FILENO) == 1;
}

ProgressLine::ProgressLine(std::string task, bool enabled)
    : task_(std::move(task)), enabled_(enabled), start_(std::chrono::steady_clock::now()) {
    if (enabled_) {
        ticker_ = std::thread([this] { tick(); });
    }
}

ProgressLine::~ProgressLine() {
    finish();
}

void ProgressLine::update(std::string_view stage, double fraction) {
    if (!enabled_) {
        return;
    }
    const std::lock_guard lock(mutex_);
    if (done_) {
        return;
    }
    const bool changed = stage != stage_;
    stage_ = stage;
    fraction_ = std::isfinite(fraction) ? std::clamp(fraction, 0.0, 1.0) : 0.0;
    if (changed) {
        draw_locked();
    }
}

void ProgressLine::finish() {
    if (!enabled_) {
        return;
    }
    {
        const std::lock_guard lock(mutex_);
        if (done_) {
            return;
        }
        done_ = true;
        if (drawn_) {
            std::fputs("\r\033[K", stderr);
            std::fflush(stderr);
        }
    }
    wake_.notify_all();
    if (ticker_.joinable()) {
        ticker_.join();
    }
}

void ProgressLine::draw_locked() {
    if (stage_.empty()) {
        return;
    }
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::fprintf(stderr, "\r\033[Kramus: %s: %s %3d%% %.1f s", task_.c_str(), stage_.c_str(),
                 static_cast<int>(std::floor(100.0 * fraction_)), elapsed);
    std::fflush(stderr);
    drawn_ = true;
}

void ProgressLine::tick() {
    std::unique_lock lock(mutex_);
    while (!done_) {
        wake_.wait_for(lock, std::chrono::duration<double>(kRedrawSeconds),
                       [this] { return done_; });
        if (!done_) {
            draw_locked();
        }
    }
}

} // namespace ramus::app
