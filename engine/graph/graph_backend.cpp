#include "engine/graph/graph_backend.h"

#include "engine/core/error.h"

namespace ramus::engine {

void GraphBackend::cmd_pipeline_barrier(VkCommandBuffer cmd, const VkDependencyInfo& dependency) {
    vkCmdPipelineBarrier2(cmd, &dependency);
}

namespace {

[[noreturn]] void no_aliasing() {
    throw Error("graph backend does not support memory aliasing");
}

} // namespace

VkMemoryRequirements GraphBackend::image_memory_requirements(const PhysicalImageDesc&) {
    no_aliasing();
}

GraphMemory GraphBackend::allocate_memory(const VkMemoryRequirements&) {
    no_aliasing();
}

void GraphBackend::free_memory(const GraphMemory&) {
    no_aliasing();
}

PhysicalImage GraphBackend::create_aliased_image(const PhysicalImageDesc&, const GraphMemory&,
                                                 VkDeviceSize) {
    no_aliasing();
}

} // namespace ramus::engine
