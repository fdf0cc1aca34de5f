#include "engine/vulkan/allocator.h"

#include "engine/core/error.h"

#include <algorithm>
#include <string>

namespace ramus::engine {
namespace {
VkDeviceSize align_up(VkDeviceSize value, VkDeviceSize alignment) {
    return (value + alignment - 1) / alignment * alignment;
}
} // namespace

Allocator::Allocator(VkPhysicalDevice physical_device, VkDevice device, VkDeviceSize block_size)
    : device_(device), block_size_(block_size) {
    vkGetPhysicalDeviceMemoryProperties(physical_device, &memory_properties_);
    VkPhysicalDeviceProperties properties{};
    vkGetPhysicalDeviceProperties(physical_device, &properties);
    granularity_ = std::max<VkDeviceSize>(1, properties.limits.bufferImageGranularity);
}

Allocator::~Allocator() {
    for (Block& block : blocks_) {
        if (block.mapped) {
            vkUnmapMemory(device_, block.memory);
        }
        vkFreeMemory(device_, block.memory, nullptr);
    }
}

std::uint32_t Allocator::choose_memory_type(std::uint32_t type_bits, MemoryUsage usage) const {
    VkMemoryPropertyFlags required = 0;
    VkMemoryPropertyFlags preferred = 0;
    switch (usage) {
    case MemoryUsage::DeviceLocal:
        preferred = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
        break;
    case MemoryUsage::Upload:
        required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
        break;
    case MemoryUsage::Readback:
        required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
        preferred = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
        break;
    }
    int best = -1;
    for (std::uint32_t i = 0; i < memory_properties_.memoryTypeCount; ++i) {
        const VkMemoryPropertyFlags flags = memory_properties_.memoryTypes[i].propertyFlags;
        if (!(type_bits & (1u << i)) || (flags & required) != required) {
            continue;
        }
        if ((flags & preferred) == preferred) {
            return i;
        }
        if (best < 0) {
            best = static_cast<int>(i);
        }
    }
    if (best < 0) {
        throw VulkanError("no Vulkan memory type fits the resource", VK_ERROR_OUT_OF_DEVICE_MEMORY);
    }
    return static_cast<std::uint32_t>(best);
}

bool Allocator::try_place(Block& block, std::uint32_t index, VkDeviceSize size,
                          VkDeviceSize alignment, Allocation& out) {
    for (auto it = block.free_ranges.begin(); it != block.free_ranges.end(); ++it) {
        const VkDeviceSize start = it->first;
        const VkDeviceSize end = it->first + it->second;
        const VkDeviceSize offset = align_up(start, alignment);
        if (offset + size > end) {
            continue;
        }
        block.free_ranges.erase(it);
        if (offset > start) {
            block.free_ranges.emplace(start, offset - start);
        }
        if (offset + size < end) {
            block.free_ranges.emplace(offset + size, end - (offset + size));
        }
        block.used += size;
        ++block.allocations;
        out.memory = block.memory;
        out.offset = offset;
        out.size = size;
        out.mapped = block.mapped ? block.mapped + offset : nullptr;
        out.block = index;
        out.memory_type = block.memory_type;
        return true;
    }
    return false;
}

Allocation Allocator::allocate(const VkMemoryRequirements& requirements, MemoryUsage usage) {
    if (requirements.size == 0) {
        throw Error("cannot allocate an empty memory range");
    }
    const std::uint32_t type = choose_memory_type(requirements.memoryTypeBits, usage);
    const VkDeviceSize alignment = std::max(requirements.alignment, granularity_);
    const VkDeviceSize size = align_up(requirements.size, granularity_);
    const bool host_visible = usage != MemoryUsage::DeviceLocal;

    std::lock_guard lock(mutex_);
    Allocation allocation;
    for (std::uint32_t i = 0; i < blocks_.size(); ++i) {
        Block& block = blocks_[i];
        if (block.memory_type == type && (!host_visible || block.mapped) &&
            try_place(block, i, size, alignment, allocation)) {
            return allocation;
        }
    }
    Block block;
    block.size = std::max(block_size_, align_up(size, granularity_));
    block.memory_type = type;
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = block.size;
    info.memoryTypeIndex = type;
    RAMUS_VK_CHECK(vkAllocateMemory(device_, &info, nullptr, &block.memory));
    const VkMemoryPropertyFlags flags = memory_properties_.memoryTypes[type].propertyFlags;
    if (flags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) {
        void* mapped = nullptr;
        const VkResult result = vkMapMemory(device_, block.memory, 0, VK_WHOLE_SIZE, 0, &mapped);
        if (result != VK_SUCCESS) {
            vkFreeMemory(device_, block.memory, nullptr);
            throw VulkanError::call_failed("vkMapMemory", result);
        }
        block.mapped = static_cast<std::byte*>(mapped);
    }
    block.free_ranges.emplace(0, block.size);
    blocks_.push_back(std::move(block));
    const auto index = static_cast<std::uint32_t>(blocks_.size() - 1);
    if (!try_place(blocks_.back(), index, size, alignment, allocation)) {
        throw Error("internal: a fresh memory block cannot hold its allocation");
    }
    return allocation;
}

void Allocator::free(const Allocation& allocation) noexcept {
    if (!allocation) {
        return;
    }
    std::lock_guard lock(mutex_);
    Block& block = blocks_[allocation.block];
    VkDeviceSize start = allocation.offset;
    VkDeviceSize size = allocation.size;
    auto next = block.free_ranges.lower_bound(start);
    if (next != block.free_ranges.end() && next->first == start + size) {
        size += next->second;
        next = block.free_ranges.erase(next);
    }
    if (next != block.free_ranges.begin()) {
        auto prev = std::prev(next);
        if (prev->first + prev->second == start) {
            start = prev->first;
            size += prev->second;
            block.free_ranges.erase(prev);
        }
    }
    block.free_ranges.emplace(start, size);
    block.used -= allocation.size;
    --block.allocations;
}

Allocator::Stats Allocator::stats() const {
    std::lock_guard lock(mutex_);
    Stats stats;
    stats.blocks = blocks_.size();
    for (const Block& block : blocks_) {
        stats.block_bytes += block.size;
        stats.used_bytes += block.used;
        stats.allocations += block.allocations;
    }
    return stats;
}

} // namespace ramus::engine
