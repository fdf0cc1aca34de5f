#pragma once
// Replayed input for tests and scripts (`ramus view --script FILE`). One event per line, timed by
// the frame number it applies before (0 = before the first frame); '#' starts a comment:
//   <frame> resize <width> <height>     ask the window system for a new client size
//   <frame> drag <dx> <dy>              left-button drag by pixels (orbit)
//   <frame> pan <dx> <dy>               middle-button (or shift+left) drag by pixels (pan)
//   <frame> scroll <notches>            wheel (positive = closer)
//   <frame> key <name>                  a key press: one letter/digit, or left/right/up/down,
//                                       plus/minus; "shift+" before a name holds shift
//   <frame> style <key> <value>         sets a style key as the UI does (rest of the line is
//                                       the value, as after `ramus render --KEY`)
//   <frame> click <x> <y>               left click without motion (picks a source vertex)
//   <frame> wait                        hold the frame counter until the background
//                                       parameterization (and any new-source solve) is done
// Frame numbers must not decrease. Throws std::invalid_argument naming the line on bad input.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace ramus::app::viewer {

struct ScriptEvent {
    enum class Kind { resize, drag, pan, scroll, key, click, wait, style };
    std::uint64_t frame = 0;
    Kind kind = Kind::key;
    double a = 0.0, b = 0.0; ///< resize w,h / drag, pan dx,dy / scroll notches / click x,y
    std::string key;         ///< key name, lower case ("shift+left"); style: the style key
    std::string value;       ///< style: the value text
};

std::vector<ScriptEvent> parse_input_script(const std::string& text);
std::vector<ScriptEvent> read_input_script(const std::filesystem::path& path);

} // namespace ramus::app::viewer
