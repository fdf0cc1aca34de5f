#pragma once
// Frames in flight: a ring of kFramesInFlight slots, each with its own command pool and command
// buffer, GPU timestamp queries and deletion queue, ordered by one timeline semaphore whose value
// is the number of the last finished frame. begin() waits only for the frame that used the slot
// kFramesInFlight frames ago, so the CPU records frame k+1 while the GPU still runs frame k.
//
// Resources a frame may still use are retired with defer(): the deleter runs once every frame
// submitted so far has finished (at a later begin() of any slot, or in wait_idle()/the
// destructor), never while the GPU can touch them.
//
// Usage:
//   FrameLoop loop(context);
//   FrameSlot& slot = loop.begin();         // waits for the slot's previous frame
//   graph.execute(slot.cmd, &slot.timestamps);
//   const std::uint64_t frame = loop.submit(slot);
//   ...
//   loop.wait(frame);                       // e.g. before reading a readback buffer
#include "engine/vulkan/graph_timestamps.h"
#include "engine/vulkan/handle.h"

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include <vulkan/vulkan.h>

namespace ramus::engine {

class Context;

inline constexpr std::uint32_t kFramesInFlight = 2;

struct FrameSlot {
    std::uint32_t index = 0; ///< 0 .. kFramesInFlight - 1
    std::uint64_t frame = 0; ///< the frame number being recorded (1, 2, ...)
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    std::unique_ptr<GraphTimestamps> timestamps; ///< reset by begin()
    bool recording = false;
    UniqueCommandPool pool;
};

/// Binary semaphores of a submission (e.g. a swapchain image's acquire and present).
struct FrameSubmitSync {
    VkSemaphore wait = VK_NULL_HANDLE;
    VkPipelineStageFlags2 wait_stages = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkSemaphore signal = VK_NULL_HANDLE;
};

class FrameLoop {
public:
    /// max_timed_passes: timestamp scopes per frame (one per executed graph pass).
    explicit FrameLoop(Context& context, std::uint32_t max_timed_passes = 64);
    ~FrameLoop(); ///< waits for every submitted frame, runs the deletion queue
    FrameLoop(const FrameLoop&) = delete;
    FrameLoop& operator=(const FrameLoop&) = delete;

    /// The next slot, recording: waits for its previous frame, runs the deleters that are due,
    /// resets its command buffer and timestamps and begins the command buffer.
    FrameSlot& begin();
    /// Ends the slot's command buffer and submits it; the timeline reaches the returned frame
    /// number when it has finished.
    std::uint64_t submit(FrameSlot& slot, const FrameSubmitSync& sync = {});
    /// Blocks until `frame` has finished on the GPU.
    void wait(std::uint64_t frame);
    /// Whether `frame` has finished (no wait).
    bool finished(std::uint64_t frame) const;
    /// Blocks until every submitted frame has finished and runs every deleter.
    void wait_idle();
    /// Runs `deleter` once every frame submitted so far (and the one being recorded) finished.
    void defer(std::function<void()> deleter);

    std::uint64_t last_submitted() const noexcept { return submitted_; }
    /// The slot the next begin() returns.
    std::uint32_t next_slot() const noexcept { return next_; }
    std::uint64_t completed() const; ///< the timeline's value
    const FrameSlot& slot(std::uint32_t index) const { return slots_.at(index); }

private:
    void collect(std::uint64_t completed);

    Context& context_;
    UniqueSemaphore timeline_;
    std::array<FrameSlot, kFramesInFlight> slots_;
    std::uint32_t next_ = 0;
    std::uint64_t recorded_ = 0;  ///< frame numbers handed out by begin()
    std::uint64_t submitted_ = 0; ///< the last submitted frame
    struct Deferred {
        std::uint64_t after = 0; ///< runs once the timeline reaches this
        std::function<void()> deleter;
    };
    std::vector<Deferred> deferred_;
};

} // namespace ramus::engine
