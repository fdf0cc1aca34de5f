// `ramus bench geometry` — placeholder until its issue lands; replaced by the real command.
#include "tools/app/commands.h"

#include <stdexcept>

namespace ramus::app {
void add_bench_geometry_command(CLI::App& bench, CommandRun& run) {
    CLI::App* sub = bench.add_subcommand("geometry", "geometry benchmark (not built yet)");
    sub->allow_extras();
    sub->callback([&run] {
        run = [] () -> int { throw std::runtime_error("'ramus bench geometry' is not implemented yet"); };
    });
}
} // namespace ramus::app
