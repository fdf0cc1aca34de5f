#pragma once
// Each `ramus` subcommand lives in its own file under tools/app/ and registers itself on the root
// CLI11 app here. A command's run function returns the exit code; failures throw (geometry::Error,
// engine::Error, std::invalid_argument for bad option values), which main() turns into one line
// `ramus: error: ...` and exit code 1. Usage errors (CLI11 parse errors) exit with 2.
#include <CLI/CLI.hpp>
#include <functional>

namespace ramus::app {

/// What main() runs after parsing: set by the selected subcommand's callback.
using CommandRun = std::function<int()>;

void add_param_command(CLI::App& root, CommandRun& run);
void add_render_command(CLI::App& root, CommandRun& run);
void add_view_command(CLI::App& root, CommandRun& run);
void add_demo_command(CLI::App& root, CommandRun& run);
/// `bench` is a parent command; bench_geometry, bench_jfa and bench_frame add themselves under it.
void add_bench_geometry_command(CLI::App& bench, CommandRun& run);
void add_bench_jfa_command(CLI::App& bench, CommandRun& run);
void add_bench_frame_command(CLI::App& bench, CommandRun& run);

} // namespace ramus::app
