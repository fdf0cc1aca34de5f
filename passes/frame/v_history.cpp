#include "passes/frame/v_history.h"

#include "engine/vulkan/context.h"

#include <cmath>
#include <string>

namespace ramus::frame {

bool camera_cut(const engine::CameraMatrices& previous, const engine::CameraMatrices& camera) {
    // A zoom (field of view, aspect) is a cut; the near and far planes (which follow the
    // bounds about the view) do not move the image.
    const auto same = [](float a, float b) {
        return std::abs(a - b) <= 1e-4f * std::abs(a);
    };
    if (!same(previous.tan_half_fov_x, camera.tan_half_fov_x) ||
        !same(previous.tan_half_fov_y, camera.tan_half_fov_y)) {
        return true;
    }
    const glm::vec3 d0 = glm::normalize(previous.target - previous.eye);
    const glm::vec3 d1 = glm::normalize(camera.target - camera.eye);
    const float cos_cut = std::cos(glm::radians(kCutDegrees));
    const float reach = std::max(previous.distance, 1e-20f);
    return !(glm::dot(d0, d1) >= cos_cut) ||
           !(glm::length(camera.eye - previous.eye) <= kCutDistance * reach);
}

CoherentVFrame VHistory::begin_frame(engine::RenderGraph& graph,
                                     const engine::CameraMatrices& camera, VkExtent2D extent,
                                     float blend, float depth_tolerance) {
    if (!images_[0] || images_[0].extent().width != extent.width ||
        images_[0].extent().height != extent.height) {
        context_->wait_idle(); // frames in flight may still use the old pair
        engine::ImageCreateInfo info;
        info.format = passes::kVHistoryFormat;
        info.extent = extent;
        info.usage = VK_IMAGE_USAGE_STORAGE_BIT;
        for (engine::Image& image : images_) {
            image = engine::Image(*context_, info);
        }
        written_ = {false, false};
    }
    const int write = next_, read = 1 - next_;
    const auto import = [&](int i, const char* name) {
        engine::ImportedImage im;
        im.image = images_[i].handle();
        im.view = images_[i].view();
        im.format = passes::kVHistoryFormat;
        im.extent = extent;
        if (written_[i]) {
            im.initial = {VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                          VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};
        }
        im.final = {VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                    VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};
        return graph.import_image(name, im);
    };
    CoherentVFrame f;
    f.read = import(read, "v.history.previous");
    f.write = import(write, "v.history");
    // The image this frame reads was written by the frame before (and not dropped since).
    const bool usable = written_[read] && !camera_cut(camera_, camera);
    f.params =
        usable ? passes::coherent_params(camera, camera_, extent) : passes::VCoherentParams{};
    f.params.extent = extent;
    // The camera did not move: this view's own V, exactly (no history read).
    const bool still = usable && camera_.view == camera.view;
    f.params.history_valid = usable && !still;
    f.params.blend = blend;
    f.params.depth_tolerance = depth_tolerance;
    written_[write] = true;
    next_ = read;
    camera_ = camera;
    return f;
}

} // namespace ramus::frame
