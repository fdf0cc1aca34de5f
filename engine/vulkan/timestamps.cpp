#include "engine/vulkan/timestamps.h"

#include "engine/core/error.h"
#include "engine/vulkan/context.h"

namespace ramus::engine {

TimestampQueries::TimestampQueries(Context& context, std::uint32_t max_scopes)
    : device_(context.device()), max_scopes_(max_scopes),
      period_ns_(context.timestamp_period_ns()) {
    const std::uint32_t bits = context.timestamp_valid_bits();
    if (bits == 0) {
        throw VulkanError("the Vulkan queue does not support timestamps",
                          VK_ERROR_FEATURE_NOT_PRESENT);
    }
    mask_ = bits >= 64 ? ~std::uint64_t{0} : ((std::uint64_t{1} << bits) - 1);
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = 2 * max_scopes;
    VkQueryPool pool = VK_NULL_HANDLE;
    RAMUS_VK_CHECK(vkCreateQueryPool(device_, &info, nullptr, &pool));
    pool_ = UniqueQueryPool(device_, pool);
    reset();
}

void TimestampQueries::reset() {
    names_.clear();
    vkResetQueryPool(device_, pool_.get(), 0, 2 * max_scopes_);
}

std::uint32_t TimestampQueries::begin(VkCommandBuffer cmd, std::string name) {
    if (names_.size() >= max_scopes_) {
        throw Error("too many timestamp scopes (at most " + std::to_string(max_scopes_) + ")");
    }
    const auto scope = static_cast<std::uint32_t>(names_.size());
    names_.push_back(std::move(name));
    // ALL_COMMANDS, not TOP_OF_PIPE: the scope starts once the work recorded before it (the
    // previous pass and the barriers in between) has finished. With TOP_OF_PIPE, lavapipe stamps
    // the start as soon as the command is reached, while earlier dispatches still run, and the
    // time lands in whichever later scope waits for them (JFA steps read 0.03 ms, then one 5 ms).
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_.get(), 2 * scope);
    return scope;
}

void TimestampQueries::end(VkCommandBuffer cmd, std::uint32_t scope) {
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_.get(), 2 * scope + 1);
}

std::vector<ScopeTiming> TimestampQueries::results() const {
    std::vector<ScopeTiming> out;
    if (names_.empty()) {
        return out;
    }
    std::vector<std::uint64_t> ticks(2 * names_.size());
    RAMUS_VK_CHECK(vkGetQueryPoolResults(
        device_, pool_.get(), 0, static_cast<std::uint32_t>(ticks.size()),
        ticks.size() * sizeof(std::uint64_t), ticks.data(), sizeof(std::uint64_t),
        VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    for (std::size_t i = 0; i < names_.size(); ++i) {
        const std::uint64_t delta = (ticks[2 * i + 1] - ticks[2 * i]) & mask_;
        out.push_back({names_[i], static_cast<double>(delta) * period_ns_ * 1e-6});
    }
    return out;
}

double TimestampQueries::span_ms() const {
    if (names_.empty()) {
        return 0.0;
    }
    const auto last = static_cast<std::uint32_t>(2 * names_.size() - 1);
    std::uint64_t first_tick = 0, last_tick = 0;
    RAMUS_VK_CHECK(vkGetQueryPoolResults(device_, pool_.get(), 0, 1, sizeof(first_tick),
                                         &first_tick, sizeof(std::uint64_t),
                                         VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    RAMUS_VK_CHECK(vkGetQueryPoolResults(device_, pool_.get(), last, 1, sizeof(last_tick),
                                         &last_tick, sizeof(std::uint64_t),
                                         VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    return static_cast<double>((last_tick - first_tick) & mask_) * period_ns_ * 1e-6;
}

} // namespace ramus::engine
