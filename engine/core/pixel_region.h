#pragma once
// A rectangle of a frame in pixels, for the passes that cover part of a frame only (the JFA, the
// composite). width == 0 means the whole frame.
#include <cstdint>

namespace ramus::engine {

struct PixelRegion {
    std::int32_t x = 0, y = 0;
    std::uint32_t width = 0, height = 0;
    bool whole_frame() const noexcept { return width == 0; }
};

} // namespace ramus::engine
