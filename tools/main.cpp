// `ramus`: parameterize and illustrate tree-like tubular surfaces (see README.md).
#include "tools/app/commands.h"

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
    CLI::App app{"ramus: parameterization and illustrative rendering of vessel trees"};
    app.require_subcommand(1);
    app.set_version_flag("--version", std::string("ramus 0.1.0"));
    ramus::app::CommandRun run;
    ramus::app::add_param_command(app, run);
    ramus::app::add_render_command(app, run);
    ramus::app::add_view_command(app, run);
    ramus::app::add_demo_command(app, run);
    ramus::app::add_batch_command(app, run);
    CLI::App* bench = app.add_subcommand("bench", "benchmarks (printed figures, CSV, SVG)");
    bench->require_subcommand(1);
    ramus::app::add_bench_geometry_command(*bench, run);
    ramus::app::add_bench_jfa_command(*bench, run);
    ramus::app::add_bench_frame_command(*bench, run);
    ramus::app::add_bench_coherence_command(*bench, run);
    try {
        app.parse(argc, argv);
    } catch (const CLI::Success& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        // Bad usage is one `ramus: error:` line too (DESIGN.md), not CLI11's two-line message.
        std::fprintf(stderr, "ramus: error: %s (see --help)\n", e.what());
        return 2;
    }
    // Exit codes (DESIGN.md): 0 success, 1 bad input or failed work, 2 bad usage. Option values
    // are checked where they are used and throw std::invalid_argument: bad usage too.
    try {
        return run ? run() : 2;
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "ramus: error: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "ramus: error: %s\n", e.what());
        return 1;
    }
}
