// `ramus param` — placeholder until its issue lands; replaced by the real command.
#include "tools/app/commands.h"

#include <stdexcept>

namespace ramus::app {
void add_param_command(CLI::App& root, CommandRun& run) {
    CLI::App* sub = root.add_subcommand("param", "param (not built yet)");
    sub->allow_extras();
    sub->callback([&run] {
        run = [] () -> int { throw std::runtime_error("'ramus param' is not implemented yet"); };
    });
}
} // namespace ramus::app
