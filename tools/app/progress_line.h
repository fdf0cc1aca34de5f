#pragma once
// One updating progress line on stderr while long work runs (../shared/DESIGN.md: "Long work
// prints progress to stderr when it is a terminal"):
//     ramus: param: factorizing  45%  3.2 s
// redrawn in place (carriage return + erase to the end of the line). A ticker thread redraws it
// every kRedrawSeconds so the elapsed time moves during a long stage (a 2 s factorization reports
// nothing itself); the line is erased when the work ends, normally or by an exception, so what is
// left on the terminal is what the command prints anyway (results, `ramus: error:` lines).
// Where stderr is not a terminal (pipes, logs, CI, the tests' captured stderr) it prints nothing.
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>

namespace ramus::app {

inline constexpr double kRedrawSeconds = 0.2;

/// Whether stderr is a terminal (isatty), where progress lines are printed.
bool stderr_is_terminal();

class ProgressLine {
public:
    /// `task` names the work ("param", "bench geometry"). Disabled (silent, no thread) unless
    /// `enabled`.
    explicit ProgressLine(std::string task, bool enabled = stderr_is_terminal());
    ~ProgressLine(); ///< erases the line
    ProgressLine(const ProgressLine&) = delete;
    ProgressLine& operator=(const ProgressLine&) = delete;

    /// The current stage and the fraction of the whole work done (clamped to [0, 1]); drawn at
    /// once when the stage changes. Thread-safe.
    void update(std::string_view stage, double fraction);
    /// Erases the line and stops redrawing (the destructor does it too).
    void finish();
    [[nodiscard]] bool enabled() const { return enabled_; }

private:
    void draw_locked();
    void tick();

    std::string task_;
    bool enabled_ = false;
    std::chrono::steady_clock::time_point start_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::string stage_;
    double fraction_ = 0.0;
    bool drawn_ = false, done_ = false;
    std::thread ticker_;
};

} // namespace ramus::app
