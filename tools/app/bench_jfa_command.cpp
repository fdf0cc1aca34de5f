// `ramus bench jfa` — placeholder until its issue lands; replaced by the real command.
#include "tools/app/commands.h"

#include <stdexcept>

namespace ramus::app {
void add_bench_jfa_command(CLI::App& bench, CommandRun& run) {
    CLI::App* sub = bench.add_subcommand("jfa", "jfa benchmark (not built yet)");
    sub->allow_extras();
    sub->callback([&run] {
        run = [] () -> int { throw std::runtime_error("'ramus bench jfa' is not implemented yet"); };
    });
}
} // namespace ramus::app
