#pragma once
// The Vulkan GraphBackend: transient images and buffers of the render graph are engine Image and
// Buffer objects (memory from the Context's block allocator), named with VK_EXT_debug_utils when
// validation is on. Destruction waits for the device to go idle first (the graph may destroy a
// resource an earlier submission still uses), so destroy calls belong to set-up/resize time,
// never inside a frame being recorded.
#include "engine/graph/graph_backend.h"
#include "engine/vulkan/buffer.h"
#include "engine/vulkan/image.h"

#include <cstdint>
#include <unordered_map>

namespace ramus::engine {

class Context;

class VulkanGraphBackend final : public GraphBackend {
public:
    /// The context must outlive the backend, and the backend the graphs using it.
    explicit VulkanGraphBackend(Context& context) : context_(context) {}

    PhysicalImage create_image(const PhysicalImageDesc& desc) override;
    void destroy_image(const PhysicalImage& image) override;
    PhysicalBuffer create_buffer(const PhysicalBufferDesc& desc) override;
    void destroy_buffer(const PhysicalBuffer& buffer) override;

    std::size_t live_images() const noexcept { return images_.size(); }
    std::size_t live_buffers() const noexcept { return buffers_.size(); }

private:
    void wait_idle_once() noexcept;

    Context& context_;
    std::uint64_t next_id_ = 1;
    std::unordered_map<std::uint64_t, Image> images_;
    std::unordered_map<std::uint64_t, Buffer> buffers_;
};

} // namespace ramus::engine
