#include "engine/vulkan/frame_loop.h"

#include "engine/core/error.h"
#include "engine/vulkan/context.h"

#include <algorithm>

namespace ramus::engine {
namespace {

// A frame that has not finished after ten minutes is a lost device in practice.
constexpr std::uint64_t kWaitTimeoutNs = 600ull * 1000 * 1000 * 1000;

} // namespace

FrameLoop::FrameLoop(Context& context, std::uint32_t max_timed_passes) : context_(context) {
    VkDevice device = context.device();
    VkSemaphoreTypeCreateInfo type{VK_STRUCTURE_TYPE_SEMAPHORE_TYPE_CREATE_INFO};
    type.semaphoreType = VK_SEMAPHORE_TYPE_TIMELINE;
    type.initialValue = 0;
    VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    info.pNext = &type;
    VkSemaphore timeline = VK_NULL_HANDLE;
    RAMUS_VK_CHECK(vkCreateSemaphore(device, &info, nullptr, &timeline));
    timeline_ = UniqueSemaphore(device, timeline);
    for (std::uint32_t i = 0; i < kFramesInFlight; ++i) {
        FrameSlot& s = slots_[i];
        s.index = i;
        VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        pool_info.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
        pool_info.queueFamilyIndex = context.queue_family();
        VkCommandPool pool = VK_NULL_HANDLE;
        RAMUS_VK_CHECK(vkCreateCommandPool(device, &pool_info, nullptr, &pool));
        s.pool = UniqueCommandPool(device, pool);
        VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        alloc.commandPool = pool;
        alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        alloc.commandBufferCount = 1;
        RAMUS_VK_CHECK(vkAllocateCommandBuffers(device, &alloc, &s.cmd));
        s.timestamps = std::make_unique<GraphTimestamps>(context, max_timed_passes);
    }
}

FrameLoop::~FrameLoop() {
    try {
        wait_idle();
    } catch (const Error&) {
        // A lost device cannot be waited for; the handles are destroyed regardless.
        for (Deferred& d : deferred_) {
            d.deleter();
        }
    }
}

std::uint64_t FrameLoop::completed() const {
    std::uint64_t value = 0;
    RAMUS_VK_CHECK(vkGetSemaphoreCounterValue(context_.device(), timeline_.get(), &value));
    return value;
}

bool FrameLoop::finished(std::uint64_t frame) const {
    return completed() >= frame;
}

void FrameLoop::wait(std::uint64_t frame) {
    if (frame == 0 || frame > submitted_) {
        if (frame > submitted_) {
            throw Error("FrameLoop::wait: frame " + std::to_string(frame) + " was not submitted");
        }
        return;
    }
    VkSemaphore sem = timeline_.get();
    VkSemaphoreWaitInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_WAIT_INFO};
    info.semaphoreCount = 1;
    info.pSemaphores = &sem;
    info.pValues = &frame;
    const VkResult r = vkWaitSemaphores(context_.device(), &info, kWaitTimeoutNs);
    if (r == VK_TIMEOUT) {
        throw VulkanError("GPU frame did not finish within 10 minutes", VK_TIMEOUT);
    }
    RAMUS_VK_CHECK(r);
    collect(frame);
}

void FrameLoop::collect(std::uint64_t done) {
    // Deleters in the order they were deferred; each after the frames submitted before it.
    auto it = std::stable_partition(deferred_.begin(), deferred_.end(),
                                    [&](const Deferred& d) { return d.after > done; });
    std::vector<Deferred> due(std::make_move_iterator(it),
                              std::make_move_iterator(deferred_.end()));
    deferred_.erase(it, deferred_.end());
    for (Deferred& d : due) {
        d.deleter();
    }
}

FrameSlot& FrameLoop::begin() {
    FrameSlot& s = slots_[next_];
    if (s.recording) {
        throw Error("FrameLoop::begin: the previous frame of this slot was not submitted");
    }
    // The slot's previous frame was kFramesInFlight frames ago.
    if (s.frame != 0) {
        wait(s.frame);
    }
    collect(completed());
    RAMUS_VK_CHECK(vkResetCommandPool(context_.device(), s.pool.get(), 0));
    s.timestamps->reset();
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    RAMUS_VK_CHECK(vkBeginCommandBuffer(s.cmd, &begin));
    s.frame = ++recorded_;
    s.recording = true;
    next_ = (next_ + 1) % kFramesInFlight;
    return s;
}

std::uint64_t FrameLoop::submit(FrameSlot& slot, const FrameSubmitSync& sync) {
    if (!slot.recording) {
        throw Error("FrameLoop::submit: the slot is not recording");
    }
    if (slot.frame != submitted_ + 1) {
        throw Error("FrameLoop::submit: frames must be submitted in the order begin() gave them");
    }
    slot.recording = false;
    RAMUS_VK_CHECK(vkEndCommandBuffer(slot.cmd));
    VkSemaphoreSubmitInfo waits{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    waits.semaphore = sync.wait;
    waits.stageMask = sync.wait_stages;
    std::array<VkSemaphoreSubmitInfo, 2> signals{};
    signals[0].sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO;
    signals[0].semaphore = timeline_.get();
    signals[0].value = slot.frame;
    signals[0].stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    signals[1].sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO;
    signals[1].semaphore = sync.signal;
    signals[1].stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkCommandBufferSubmitInfo cb{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cb.commandBuffer = slot.cmd;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.waitSemaphoreInfoCount = sync.wait != VK_NULL_HANDLE ? 1 : 0;
    submit.pWaitSemaphoreInfos = &waits;
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cb;
    submit.signalSemaphoreInfoCount = sync.signal != VK_NULL_HANDLE ? 2 : 1;
    submit.pSignalSemaphoreInfos = signals.data();
    RAMUS_VK_CHECK(vkQueueSubmit2(context_.queue(), 1, &submit, VK_NULL_HANDLE));
    submitted_ = std::max(submitted_, slot.frame);
    return slot.frame;
}

void FrameLoop::wait_idle() {
    wait(submitted_);
    collect(submitted_);
    // Deleters deferred while a frame was recorded but never submitted: nothing uses them.
    for (Deferred& d : deferred_) {
        d.deleter();
    }
    deferred_.clear();
}

void FrameLoop::defer(std::function<void()> deleter) {
    deferred_.push_back({recorded_, std::move(deleter)});
}

} // namespace ramus::engine
