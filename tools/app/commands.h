#pragma once
// Each `ramus` subcommand lives in its own file under tools/app/ and registers itself on the root
// CLI11 app here. A command's run function returns the exit code; failures throw, and main()
// turns them into one line `ramus: error: ...`: geometry::Error and engine::Error (bad input,
// failed work) exit 1; std::invalid_argument (a bad option value) and CLI11 parse errors (bad
// usage) exit 2.
#include <CLI/CLI.hpp>
#include <functional>

namespace ramus::app {

/// What main() runs after parsing: set by the selected subcommand's callback.
using CommandRun = std::function<int()>;

void add_param_command(CLI::App& root, CommandRun& run);
void add_render_command(CLI::App& root, CommandRun& run);
void add_view_command(CLI::App& root, CommandRun& run);
void add_demo_command(CLI::App& root, CommandRun& run);
void add_batch_command(CLI::App& root, CommandRun& run);
/// `bench` is a parent command; bench_geometry, bench_jfa and bench_frame add themselves under it.
void add_bench_geometry_command(CLI::App& bench, CommandRun& run);
void add_bench_jfa_command(CLI::App& bench, CommandRun& run);
void add_bench_frame_command(CLI::App& bench, CommandRun& run);
void add_bench_coherence_command(CLI::App& bench, CommandRun& run);

} // namespace ramus::app
