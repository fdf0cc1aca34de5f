#pragma once
// A rectangle of a frame in pixels, for the passes that cover part of a frame only (the JFA, the
// composite). width == 0 means the whole frame.
#include <cstdint>
#include <string>

namespace ramus::engine {

struct PixelRegion {
    std::int32_t x = 0, y = 0;
    std::uint32_t width = 0, height = 0;
    bool whole_frame() const noexcept { return width == 0; }
    /// The rectangle in a width x height frame: itself, or the whole frame when whole_frame().
    PixelRegion in_frame(std::uint32_t frame_width, std::uint32_t frame_height) const noexcept {
        return whole_frame() ? PixelRegion{0, 0, frame_width, frame_height} : *this;
    }
    /// Whether it is a non-empty rectangle inside a width x height frame.
    bool inside(std::uint32_t frame_width, std::uint32_t frame_height) const noexcept {
        return x >= 0 && y >= 0 && width > 0 && height > 0 &&
               std::uint64_t(x) + width <= frame_width && std::uint64_t(y) + height <= frame_height;
    }
    /// "x,y WxH", for messages.
    std::string to_string() const {
        return std::to_string(x) + "," + std::to_string(y) + " " + std::to_string(width) + "x" +
               std::to_string(height);
    }
};

} // namespace ramus::engine
