#include "tools/app/style_flags.h"

namespace ramus::app {

void add_style_flags(CLI::App& command, StyleFlags& flags) {
    command.add_option("--style-file", flags.style_file,
                       "JSON object of style parameters (keys as the flags below, without --)");
    for (const frame::StyleParameter& p : frame::style_parameters()) {
        command.add_option("--" + p.key, flags.values[p.key],
                           p.help + " (default " + p.default_value + ")");
    }
}

frame::StyleSettings resolve_style_options(const StyleFlags& flags) {
    return frame::make_style_settings(flags.style_file, flags.values);
}

} // namespace ramus::app
