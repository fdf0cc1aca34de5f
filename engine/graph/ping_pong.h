#pragma once
// PingPong: two transient images of one description that passes alternate between (the JFA's
// ceil(log2 n) steps). Each write goes to target(); advance() records the new version and flips
// which image holds the latest result. After the first write, current() is the image to read and
// latest_index() says which physical image (0 or 1) holds it: after N writes, (N - 1) % 2.
#include <array>
#include <cstdint>

#include "engine/graph/graph_handles.h"

namespace ramus::engine {

struct PingPong {
    std::array<ImageHandle, 2> images{}; ///< the newest version of image 0 and image 1
    std::uint32_t writes = 0;            ///< writes recorded with advance()

    /// The image the next write goes to (image 0 first).
    ImageHandle target() const noexcept { return images[writes % 2]; }
    /// The image holding the latest result. Precondition: writes > 0 (throws GraphError).
    ImageHandle current() const;
    /// 0 or 1: which image holds the latest result. Precondition: writes > 0 (throws GraphError).
    std::uint32_t latest_index() const;
    /// Records that a pass wrote target(): written must be the version write(target()) returned
    /// (throws GraphError otherwise).
    void advance(ImageHandle written);
};

} // namespace ramus::engine
