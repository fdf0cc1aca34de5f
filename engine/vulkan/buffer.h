#pragma once
// A VkBuffer with memory sub-allocated from the Context's Allocator (move-only RAII).
#include "engine/vulkan/allocator.h"
#include "engine/vulkan/handle.h"

#include <cstddef>
#include <span>

#include <vulkan/vulkan.h>

namespace ramus::engine {

class Context;

class Buffer {
public:
    Buffer() = default;
    /// size > 0 bytes. Upload/Readback memory is persistently mapped (mapped() non-null).
    Buffer(Context& context, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUsage memory);
    Buffer(Buffer&& other) noexcept;
    Buffer& operator=(Buffer&& other) noexcept;
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;
    ~Buffer();

    VkBuffer handle() const noexcept { return buffer_.get(); }
    VkDeviceSize size() const noexcept { return size_; }
    VkBufferUsageFlags usage() const noexcept { return usage_; }
    const Allocation& allocation() const noexcept { return allocation_; }
    /// Host pointer to the buffer's first byte, or null when not host-visible.
    std::byte* mapped() const noexcept { return allocation_.mapped; }
    explicit operator bool() const noexcept { return static_cast<bool>(buffer_); }

    /// Copies bytes into a host-visible buffer at offset (throws Error if not mapped or out of
    /// range). Memory is coherent: no flush needed.
    void write(std::span<const std::byte> bytes, VkDeviceSize offset = 0);

private:
    void release() noexcept;

    Allocator* allocator_ = nullptr;
    UniqueBuffer buffer_;
    Allocation allocation_;
    VkDeviceSize size_ = 0;
    VkBufferUsageFlags usage_ = 0;
};

} // namespace ramus::engine
