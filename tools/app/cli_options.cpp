#include "tools/app/cli_options.h"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace ramus::app {
namespace {

bool parse_uint(const std::string& s, std::uint64_t& out) {
    if (s.empty() || s.size() > 12) {
        return false;
    }
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc() && end == s.data() + s.size();
}

bool parse_float(const std::string& s, float& out) {
    if (s.empty()) {
        return false;
    }
    try {
        std::size_t used = 0;
        out = std::stof(s, &used);
        return used == s.size() && std::isfinite(out);
    } catch (const std::exception&) {
        return false;
    }
}

} // namespace

ImageSize parse_image_size(const std::string& text) {
    const std::size_t x = text.find_first_of("xX");
    std::uint64_t w = 0, h = 0;
    if (x == std::string::npos || !parse_uint(text.substr(0, x), w) ||
        !parse_uint(text.substr(x + 1), h)) {
        throw std::invalid_argument("invalid size '" + text +
                                    "' (expected WIDTHxHEIGHT, e.g. 1920x1080)");
    }
    if (w == 0 || h == 0) {
        throw std::invalid_argument("invalid size '" + text +
                                    "': width and height must be at least 1");
    }
    if (w > kMaxImageSide || h > kMaxImageSide || w * h > kMaxImagePixels) {
        throw std::invalid_argument("size '" + text + "' is too large (at most " +
                                    std::to_string(kMaxImageSide) + " per side and " +
                                    std::to_string(kMaxImagePixels) + " pixels)");
    }
    return {static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h)};
}

engine::OrbitCameraSpec parse_camera(const std::string& text) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = text.find(',', start);
        parts.push_back(text.substr(start, comma - start));
        if (comma == std::string::npos) {
            break;
        }
        start = comma + 1;
    }
    const std::string usage = "invalid camera '" + text +
                              "' (expected azimuth,elevation[,distance] in degrees and mesh units)";
    if (parts.size() < 2 || parts.size() > 3) {
        throw std::invalid_argument(usage);
    }
    engine::OrbitCameraSpec spec;
    if (!parse_float(parts[0], spec.azimuth_deg) || !parse_float(parts[1], spec.elevation_deg)) {
        throw std::invalid_argument(usage);
    }
    if (spec.elevation_deg < -89.0f || spec.elevation_deg > 89.0f) {
        throw std::invalid_argument("invalid camera '" + text +
                                    "': elevation must be within [-89, 89] degrees");
    }
    if (parts.size() == 3) {
        if (!parse_float(parts[2], spec.distance)) {
            throw std::invalid_argument(usage);
        }
        if (!(spec.distance > 0.0f)) {
            throw std::invalid_argument("invalid camera '" + text + "': distance must be positive");
        }
    }
    return spec;
}

engine::UpAxis parse_up_axis(const std::string& text) {
    if (text == "y" || text == "Y") {
        return engine::UpAxis::Y;
    }
    if (text == "z" || text == "Z") {
        return engine::UpAxis::Z;
    }
    throw std::invalid_argument("invalid up axis '" + text + "' (expected y or z)");
}

} // namespace ramus::app
