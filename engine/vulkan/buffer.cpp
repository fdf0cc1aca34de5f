#include "engine/vulkan/buffer.h"

#include "engine/core/error.h"
#include "engine/vulkan/context.h"

#include <cstring>
#include <utility>

namespace ramus::engine {

Buffer::Buffer(Context& context, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUsage memory)
    : allocator_(&context.allocator()), size_(size), usage_(usage) {
    if (size == 0) {
        throw Error("cannot create an empty buffer");
    }
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VkBuffer handle = VK_NULL_HANDLE;
    RAMUS_VK_CHECK(vkCreateBuffer(context.device(), &info, nullptr, &handle));
    buffer_ = UniqueBuffer(context.device(), handle);
    VkMemoryRequirements requirements{};
    vkGetBufferMemoryRequirements(context.device(), handle, &requirements);
    allocation_ = allocator_->allocate(requirements, memory);
    const VkResult bound =
        vkBindBufferMemory(context.device(), handle, allocation_.memory, allocation_.offset);
    if (bound != VK_SUCCESS) {
        release();
        throw VulkanError::call_failed("vkBindBufferMemory", bound);
    }
}

Buffer::Buffer(Buffer&& other) noexcept
    : allocator_(other.allocator_), buffer_(std::move(other.buffer_)),
      allocation_(std::exchange(other.allocation_, Allocation{})), size_(other.size_),
      usage_(other.usage_) {}

Buffer& Buffer::operator=(Buffer&& other) noexcept {
    if (this != &other) {
        release();
        allocator_ = other.allocator_;
        buffer_ = std::move(other.buffer_);
        allocation_ = std::exchange(other.allocation_, Allocation{});
        size_ = other.size_;
        usage_ = other.usage_;
    }
    return *this;
}

Buffer::~Buffer() {
    release();
}

void Buffer::release() noexcept {
    buffer_.reset();
    if (allocator_ && allocation_) {
        allocator_->free(allocation_);
    }
    allocation_ = Allocation{};
}

void Buffer::write(std::span<const std::byte> bytes, VkDeviceSize offset) {
    if (!mapped()) {
        throw Error("buffer is not host-visible");
    }
    if (offset > size_ || bytes.size() > size_ - offset) {
        throw Error("buffer write out of range");
    }
    std::memcpy(mapped() + offset, bytes.data(), bytes.size());
}

} // namespace ramus::engine
