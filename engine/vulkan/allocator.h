#pragma once
// Block sub-allocator for device memory (the engine has no VMA: ../shared/STYLE.md).
// Memory is taken from the driver in large blocks (64 MiB by default, or one block of exactly the
// rounded size for a request larger than a block) and handed out by first-fit over a sorted free
// list with coalescing on free. Every sub-allocation's offset is aligned to
// max(requirement alignment, bufferImageGranularity) and its size rounded up to the granularity,
// so linear (buffer) and optimal-tiling (image) resources in one block can never share a
// granularity page. Host-visible blocks are mapped once, persistently.
// Thread-safe (one mutex). Empty blocks are kept for reuse until the allocator is destroyed.
#include <cstddef>
#include <cstdint>
#include <map>
#include <mutex>
#include <vector>

#include <vulkan/vulkan.h>

namespace ramus::engine {

/// Where a resource's memory should live.
enum class MemoryUsage {
    DeviceLocal, ///< GPU-only resources (prefers DEVICE_LOCAL).
    Upload,      ///< CPU writes, GPU reads: HOST_VISIBLE | HOST_COHERENT, mapped.
    Readback,    ///< GPU writes, CPU reads: HOST_VISIBLE | HOST_COHERENT (prefers HOST_CACHED),
                 ///< mapped.
};

/// One sub-allocation; empty (memory == VK_NULL_HANDLE) when default-constructed.
struct Allocation {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize offset = 0;
    VkDeviceSize size = 0;       ///< Reserved size (rounded up to the granularity).
    std::byte* mapped = nullptr; ///< Host pointer to offset when host-visible, else null.
    std::uint32_t block = 0;
    std::uint32_t memory_type = 0;
    explicit operator bool() const noexcept { return memory != VK_NULL_HANDLE; }
};

class Allocator {
public:
    static constexpr VkDeviceSize default_block_size = VkDeviceSize{64} << 20;

    Allocator(VkPhysicalDevice physical_device, VkDevice device,
              VkDeviceSize block_size = default_block_size);
    ~Allocator();
    Allocator(const Allocator&) = delete;
    Allocator& operator=(const Allocator&) = delete;

    /// Throws VulkanError when no memory type fits or the driver is out of memory.
    Allocation allocate(const VkMemoryRequirements& requirements, MemoryUsage usage);
    /// Returns the range to its block (no-op for an empty Allocation).
    void free(const Allocation& allocation) noexcept;

    struct Stats {
        std::size_t blocks = 0;       ///< VkDeviceMemory objects held.
        VkDeviceSize block_bytes = 0; ///< Their total size.
        VkDeviceSize used_bytes = 0;  ///< Bytes reserved by live sub-allocations.
        std::size_t allocations = 0;  ///< Live sub-allocations.
    };
    Stats stats() const;
    VkDeviceSize granularity() const noexcept { return granularity_; }
    VkDeviceSize block_size() const noexcept { return block_size_; }

private:
    struct Block {
        VkDeviceMemory memory = VK_NULL_HANDLE;
        VkDeviceSize size = 0;
        std::uint32_t memory_type = 0;
        std::byte* mapped = nullptr;
        std::map<VkDeviceSize, VkDeviceSize> free_ranges; ///< offset -> size, disjoint, coalesced.
        VkDeviceSize used = 0;
        std::size_t allocations = 0;
    };
    std::uint32_t choose_memory_type(std::uint32_t type_bits, MemoryUsage usage) const;
    bool try_place(Block& block, std::uint32_t index, VkDeviceSize size, VkDeviceSize alignment,
                   Allocation& out);

    VkDevice device_;
    VkPhysicalDeviceMemoryProperties memory_properties_{};
    VkDeviceSize granularity_ = 1;
    VkDeviceSize block_size_;
    mutable std::mutex mutex_;
    std::vector<Block> blocks_;
};

} // namespace ramus::engine
