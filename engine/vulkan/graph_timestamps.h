#pragma once
// Per-pass GPU timing of a render graph: a PassTimer that brackets every executed pass with a
// TimestampQueries scope named after the pass.
#include "engine/graph/render_graph.h"
#include "engine/vulkan/timestamps.h"

#include <string_view>
#include <vector>

namespace ramus::engine {

class GraphTimestamps final : public PassTimer {
public:
    GraphTimestamps(Context& context, std::uint32_t max_passes) : queries_(context, max_passes) {}

    /// Call before recording each frame.
    void reset() {
        queries_.reset();
        scopes_.clear();
    }
    void begin_pass(VkCommandBuffer cmd, std::uint32_t order, std::string_view name) override;
    void end_pass(VkCommandBuffer cmd, std::uint32_t order, std::string_view name) override;
    /// GPU ms per executed pass, in execution order (waits for the results).
    std::vector<ScopeTiming> results() const { return queries_.results(); }
    /// GPU ms from the first pass's start to the last pass's end (the frame's GPU time).
    double span_ms() const { return queries_.span_ms(); }

private:
    TimestampQueries queries_;
    std::vector<std::uint32_t> scopes_; // scope index per execution order
};

} // namespace ramus::engine
