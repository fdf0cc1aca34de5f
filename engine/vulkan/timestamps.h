#pragma once
// Per-pass GPU timing with timestamp queries. Each scope writes its begin and end timestamps at
// ALL_COMMANDS: the begin waits for the work recorded before the scope, the end for the scope's
// own work (../shared/LAVAPIPE.md), so consecutive scopes tile the command buffer and their sum
// is the frame's GPU time less the barriers between them. Queries are reset from the host
// (hostQueryReset) before recording.
#include "engine/vulkan/handle.h"

#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace ramus::engine {

class Context;

struct ScopeTiming {
    std::string name;
    double gpu_ms = 0.0;
};

class TimestampQueries {
public:
    /// Room for max_scopes scopes per recording. Throws VulkanError when the queue has no
    /// timestamps.
    TimestampQueries(Context& context, std::uint32_t max_scopes);

    /// Forgets the previous scopes and resets the queries (host side; call before recording).
    void reset();
    /// Writes the begin timestamp of a new scope; returns its index (throws Error when full).
    std::uint32_t begin(VkCommandBuffer cmd, std::string name);
    /// Writes the end timestamp of scope `scope`.
    void end(VkCommandBuffer cmd, std::uint32_t scope);
    /// GPU milliseconds from the first scope's begin to the last scope's end (0 without
    /// scopes); waits for the results.
    double span_ms() const;
    /// GPU milliseconds of every scope in begin() order; waits for the results.
    std::vector<ScopeTiming> results() const;

private:
    VkDevice device_;
    UniqueQueryPool pool_;
    std::uint32_t max_scopes_;
    double period_ns_;
    std::uint64_t mask_;
    std::vector<std::string> names_;
};

} // namespace ramus::engine
