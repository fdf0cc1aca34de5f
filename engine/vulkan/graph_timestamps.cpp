#include "engine/vulkan/graph_timestamps.h"

#include <string>

namespace ramus::engine {

void GraphTimestamps::begin_pass(VkCommandBuffer cmd, std::uint32_t order, std::string_view name) {
    if (scopes_.size() <= order) {
        scopes_.resize(order + 1, 0);
    }
    scopes_[order] = queries_.begin(cmd, std::string(name));
}

void GraphTimestamps::end_pass(VkCommandBuffer cmd, std::uint32_t order, std::string_view) {
    queries_.end(cmd, scopes_.at(order));
}

} // namespace ramus::engine
