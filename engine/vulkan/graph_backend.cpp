#include "engine/vulkan/graph_backend.h"

#include "engine/core/error.h"
#include "engine/vulkan/context.h"

namespace ramus::engine {

PhysicalImage VulkanGraphBackend::create_image(const PhysicalImageDesc& desc) {
    ImageCreateInfo info;
    info.format = desc.format;
    info.extent = desc.extent;
    info.usage = desc.usage;
    info.mip_levels = desc.mip_levels;
    info.array_layers = desc.array_layers;
    info.aspect = desc.aspect;
    Image image(context_, info);
    context_.set_debug_name(VK_OBJECT_TYPE_IMAGE, reinterpret_cast<std::uint64_t>(image.handle()),
                            desc.debug_name);
    PhysicalImage out;
    out.image = image.handle();
    out.view = image.view();
    out.memory_bytes = image.allocation().size;
    out.backend_id = next_id_++;
    images_.emplace(out.backend_id, std::move(image));
    return out;
}

void VulkanGraphBackend::destroy_image(const PhysicalImage& image) {
    wait_idle_once();
    images_.erase(image.backend_id);
}

PhysicalBuffer VulkanGraphBackend::create_buffer(const PhysicalBufferDesc& desc) {
    Buffer buffer(context_, desc.size, desc.usage, MemoryUsage::DeviceLocal);
    context_.set_debug_name(VK_OBJECT_TYPE_BUFFER, reinterpret_cast<std::uint64_t>(buffer.handle()),
                            desc.debug_name);
    PhysicalBuffer out;
    out.buffer = buffer.handle();
    out.memory_bytes = buffer.allocation().size;
    out.backend_id = next_id_++;
    buffers_.emplace(out.backend_id, std::move(buffer));
    return out;
}

void VulkanGraphBackend::destroy_buffer(const PhysicalBuffer& buffer) {
    wait_idle_once();
    buffers_.erase(buffer.backend_id);
}

void VulkanGraphBackend::wait_idle_once() noexcept {
    // A lost device cannot be waited for; destruction proceeds regardless.
    vkDeviceWaitIdle(context_.device());
}

} // namespace ramus::engine
