// `ramus render` — placeholder until its issue lands; replaced by the real command.
#include "tools/app/commands.h"

#include <stdexcept>

namespace ramus::app {
void add_render_command(CLI::App& root, CommandRun& run) {
    CLI::App* sub = root.add_subcommand("render", "render (not built yet)");
    sub->allow_extras();
    sub->callback([&run] {
        run = [] () -> int { throw std::runtime_error("'ramus render' is not implemented yet"); };
    });
}
} // namespace ramus::app
