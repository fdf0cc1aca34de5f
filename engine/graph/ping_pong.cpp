#include "engine/graph/ping_pong.h"

#include <string>

#include "engine/core/error.h"

namespace ramus::engine {

ImageHandle PingPong::current() const {
    return images[latest_index()];
}

std::uint32_t PingPong::latest_index() const {
    if (writes == 0) {
        throw GraphError("ping-pong pair has no result yet: no write was recorded with advance()");
    }
    return (writes - 1) % 2;
}

void PingPong::advance(ImageHandle written) {
    const ImageHandle expected = target();
    if (written.index != expected.index || written.version != expected.version + 1) {
        throw GraphError("ping-pong advance() expects the handle write() returned for target() "
                         "(image " +
                         std::to_string(writes % 2) + ", version " +
                         std::to_string(expected.version + 1) + ")");
    }
    images[writes % 2] = written;
    ++writes;
}

} // namespace ramus::engine
