#include "tools/app/viewer/input_script.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ramus::app::viewer {
namespace {

const char* const kKeys[] = {"left", "right", "up", "down", "plus", "minus"};

bool valid_key(std::string k) {
    if (k.rfind("shift+", 0) == 0) {
        k = k.substr(6);
    }
    if (k.size() == 1) {
        return std::isalnum(static_cast<unsigned char>(k[0])) != 0;
    }
    return std::find(std::begin(kKeys), std::end(kKeys), k) != std::end(kKeys);
}

} // namespace

std::vector<ScriptEvent> parse_input_script(const std::string& text) {
    std::vector<ScriptEvent> events;
    std::istringstream lines(text);
    std::string line;
    int number = 0;
    while (std::getline(lines, line)) {
        ++number;
        line = line.substr(0, line.find('#'));
        std::istringstream in(line);
        std::string first;
        if (!(in >> first)) {
            continue;
        }
        const auto fail = [&](const std::string& why) {
            throw std::invalid_argument("script line " + std::to_string(number) + ": " + why);
        };
        ScriptEvent e;
        std::size_t used = 0;
        long long frame = -1;
        try {
            frame = std::stoll(first, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != first.size() || frame < 0 || frame > 100000000) {
            fail("expected a frame number, not '" + first + "'");
        }
        e.frame = static_cast<std::uint64_t>(frame);
        if (!events.empty() && e.frame < events.back().frame) {
            fail("frame numbers must not decrease");
        }
        std::string kind;
        in >> kind;
        const auto two_numbers = [&] {
            if (!(in >> e.a >> e.b) || !std::isfinite(e.a) || !std::isfinite(e.b)) {
                fail("'" + kind + "' needs two numbers");
            }
        };
        if (kind == "resize") {
            e.kind = ScriptEvent::Kind::resize;
            two_numbers();
            if (e.a < 1 || e.b < 1 || e.a > 16384 || e.b > 16384 || e.a != std::floor(e.a) ||
                e.b != std::floor(e.b)) {
                fail("resize needs integer sizes within 1..16384");
            }
        } else if (kind == "drag") {
            e.kind = ScriptEvent::Kind::drag;
            two_numbers();
        } else if (kind == "pan") {
            e.kind = ScriptEvent::Kind::pan;
            two_numbers();
        } else if (kind == "style") {
            e.kind = ScriptEvent::Kind::style;
            if (!(in >> e.key)) {
                fail("'style' needs a key and a value");
            }
            std::getline(in >> std::ws, e.value);
            while (!e.value.empty() && std::isspace(static_cast<unsigned char>(e.value.back()))) {
                e.value.pop_back();
            }
            if (e.value.empty()) {
                fail("'style " + e.key + "' needs a value");
            }
        } else if (kind == "click") {
            e.kind = ScriptEvent::Kind::click;
            two_numbers();
        } else if (kind == "scroll") {
            e.kind = ScriptEvent::Kind::scroll;
            if (!(in >> e.a) || !std::isfinite(e.a) || std::abs(e.a) > 1000) {
                fail("scroll needs a number of notches within ±1000");
            }
        } else if (kind == "key") {
            e.kind = ScriptEvent::Kind::key;
            in >> e.key;
            std::transform(e.key.begin(), e.key.end(), e.key.begin(),
                           [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
            if (!valid_key(e.key)) {
                fail("unknown key '" + e.key + "'");
            }
        } else if (kind == "wait") {
            e.kind = ScriptEvent::Kind::wait;
        } else {
            fail("unknown event '" + kind + "'");
        }
        std::string extra;
        if (in >> extra) {
            fail("unexpected '" + extra + "'");
        }
        events.push_back(e);
    }
    return events;
}

std::vector<ScriptEvent> read_input_script(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw std::invalid_argument("cannot read script '" + path.string() + "'");
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (text.str().size() > (1u << 24)) {
        throw std::invalid_argument("script '" + path.string() + "' is larger than 16 MiB");
    }
    return parse_input_script(text.str());
}

} // namespace ramus::app::viewer
