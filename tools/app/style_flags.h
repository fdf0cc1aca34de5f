#pragma once
// The style flags of `ramus render`, `view` and `demo`: one `--KEY VALUE` option per row of the
// frame library's style table (passes/frame/style_settings.h) plus --style-file.
#include "passes/frame/style_settings.h"

#include <CLI/CLI.hpp>
#include <map>
#include <string>

namespace ramus::app {

/// Raw flag values collected by CLI11 (each key's text, empty when not given).
struct StyleFlags {
    std::string style_file;
    std::map<std::string, std::string> values;
};

/// Adds --style-file and one `--KEY` option per style parameter to a subcommand.
void add_style_flags(CLI::App& command, StyleFlags& flags);

/// Defaults, then the style file, then the flags; validated (frame::make_style_settings).
frame::StyleSettings resolve_style_options(const StyleFlags& flags);

} // namespace ramus::app
