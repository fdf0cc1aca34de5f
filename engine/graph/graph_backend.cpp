#include "engine/graph/graph_backend.h"

namespace ramus::engine {

void GraphBackend::cmd_pipeline_barrier(VkCommandBuffer cmd, const VkDependencyInfo& dependency) {
    vkCmdPipelineBarrier2(cmd, &dependency);
}

} // namespace ramus::engine
