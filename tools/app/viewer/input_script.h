#pragma once
// Replayed input for tests and scripts (`ramus view --script FILE`). One event per line, timed by
// the frame number it applies before (0 = before the first frame); '#' starts a comment:
//   <frame> resize <width> <height>     ask the window system for a new client size
//   <frame> drag <dx> <dy>              left-button drag by pixels (orbit)
//   <frame> scroll <notches>            wheel (positive = closer)
//   <frame> key <name>                  a key press: one letter/digit, or left/right/up/down,
//                                       plus/minus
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
    enum class Kind { resize, drag, scroll, key, click, wait };
    std::uint64_t frame = 0;
    Kind kind = Kind::key;
    double a = 0.0, b = 0.0; ///< resize w,h / drag dx,dy / scroll notches / click x,y
    std::string key;         ///< key name, lower case
};

std::vector<ScriptEvent> parse_input_script(const std::string& text);
std::vector<ScriptEvent> read_input_script(const std::filesystem::path& path);

} // namespace ramus::app::viewer
