#include "engine/graph/graph_access.h"

#include <string>

#include "engine/core/error.h"

namespace ramus::engine {

bool is_write_access(Access access) noexcept {
    switch (access) {
    case Access::StorageWrite:
    case Access::StorageReadWrite:
    case Access::ColorAttachment:
    case Access::DepthAttachment:
    case Access::TransferDst:
        return true;
    default:
        return false;
    }
}

bool is_image_access(Access access) noexcept {
    switch (access) {
    case Access::Indirect:
    case Access::Vertex:
    case Access::Index:
    case Access::Uniform:
        return false;
    default:
        return true;
    }
}

bool is_buffer_access(Access access) noexcept {
    switch (access) {
    case Access::Sampled:
    case Access::ColorAttachment:
    case Access::DepthAttachment:
    case Access::DepthAttachmentReadOnly:
        return false;
    default:
        return true;
    }
}

std::string_view access_name(Access access) noexcept {
    switch (access) {
    case Access::Sampled:
        return "sampled";
    case Access::StorageRead:
        return "storage read";
    case Access::StorageWrite:
        return "storage write";
    case Access::StorageReadWrite:
        return "storage read-write";
    case Access::ColorAttachment:
        return "colour attachment";
    case Access::DepthAttachment:
        return "depth attachment";
    case Access::DepthAttachmentReadOnly:
        return "depth attachment read-only";
    case Access::TransferSrc:
        return "transfer src";
    case Access::TransferDst:
        return "transfer dst";
    case Access::Indirect:
        return "indirect";
    case Access::Vertex:
        return "vertex";
    case Access::Index:
        return "index";
    case Access::Uniform:
        return "uniform";
    }
    return "unknown";
}

std::string_view pass_kind_name(PassKind kind) noexcept {
    switch (kind) {
    case PassKind::Graphics:
        return "graphics";
    case PassKind::Compute:
        return "compute";
    case PassKind::Transfer:
        return "transfer";
    }
    return "unknown";
}

namespace {

[[noreturn]] void impossible(Access access, PassKind kind, bool is_image) {
    throw GraphError(std::string(access_name(access)) + " access on " +
                     (is_image ? "an image" : "a buffer") + " is impossible in a " +
                     std::string(pass_kind_name(kind)) + " pass");
}

} // namespace

AccessInfo resolve_access(Access access, PassKind kind, bool is_image,
                          VkPipelineStageFlags2 shader_stages, bool has_stencil) {
    if (is_image ? !is_image_access(access) : !is_buffer_access(access)) {
        impossible(access, kind, is_image);
    }
    const bool graphics = kind == PassKind::Graphics;
    const bool compute = kind == PassKind::Compute;
    // The shader stage a shader access runs in, unless the declaration names it.
    VkPipelineStageFlags2 shader = shader_stages;
    if (shader == 0) {
        shader = compute ? VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT
                         : VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
    }
    AccessInfo info;
    switch (access) {
    case Access::Sampled:
        if (!graphics && !compute) {
            impossible(access, kind, is_image);
        }
        info.stages = shader;
        info.access = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;
        info.layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
        info.image_usage = VK_IMAGE_USAGE_SAMPLED_BIT;
        break;
    case Access::StorageRead:
    case Access::StorageWrite:
    case Access::StorageReadWrite:
        if (!graphics && !compute) {
            impossible(access, kind, is_image);
        }
        info.stages = shader;
        if (access != Access::StorageWrite) {
            info.access |= VK_ACCESS_2_SHADER_STORAGE_READ_BIT;
        }
        if (access != Access::StorageRead) {
            info.access |= VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
            info.write_access = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
        }
        info.layout = VK_IMAGE_LAYOUT_GENERAL;
        info.image_usage = VK_IMAGE_USAGE_STORAGE_BIT;
        info.buffer_usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
        break;
    case Access::ColorAttachment:
        if (!graphics) {
            impossible(access, kind, is_image);
        }
        info.stages = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
        // Load ops and blending read the attachment.
        info.access =
            VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
        info.write_access = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
        info.layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        info.image_usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
        break;
    case Access::DepthAttachment:
    case Access::DepthAttachmentReadOnly:
        if (!graphics) {
            impossible(access, kind, is_image);
        }
        info.stages = VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
                      VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
        info.access = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
        if (access == Access::DepthAttachment) {
            info.access |= VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
            info.write_access = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
            info.layout = has_stencil ? VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL
                                      : VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
        } else {
            info.layout = has_stencil ? VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL
                                      : VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL;
        }
        info.image_usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
        break;
    case Access::TransferSrc:
        info.stages = VK_PIPELINE_STAGE_2_TRANSFER_BIT;
        info.access = VK_ACCESS_2_TRANSFER_READ_BIT;
        info.layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
        info.image_usage = VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
        info.buffer_usage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
        break;
    case Access::TransferDst:
        info.stages = VK_PIPELINE_STAGE_2_TRANSFER_BIT;
        info.access = VK_ACCESS_2_TRANSFER_WRITE_BIT;
        info.write_access = VK_ACCESS_2_TRANSFER_WRITE_BIT;
        info.layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
        info.image_usage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
        info.buffer_usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
        break;
    case Access::Indirect:
        if (!graphics && !compute) {
            impossible(access, kind, is_image);
        }
        info.stages = VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT;
        info.access = VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT;
        info.buffer_usage = VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT;
        break;
    case Access::Vertex:
        if (!graphics) {
            impossible(access, kind, is_image);
        }
        info.stages = VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT;
        info.access = VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT;
        info.buffer_usage = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
        break;
    case Access::Index:
        if (!graphics) {
            impossible(access, kind, is_image);
        }
        info.stages = VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT;
        info.access = VK_ACCESS_2_INDEX_READ_BIT;
        info.buffer_usage = VK_BUFFER_USAGE_INDEX_BUFFER_BIT;
        break;
    case Access::Uniform:
        if (!graphics && !compute) {
            impossible(access, kind, is_image);
        }
        info.stages =
            shader_stages != 0 ? shader_stages
            : compute
                ? VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT
                : (VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT);
        info.access = VK_ACCESS_2_UNIFORM_READ_BIT;
        info.buffer_usage = VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT;
        break;
    }
    if (!is_image) {
        info.layout = VK_IMAGE_LAYOUT_UNDEFINED;
        info.image_usage = 0;
    } else {
        info.buffer_usage = 0;
    }
    return info;
}

bool is_depth_format(VkFormat format) noexcept {
    switch (format) {
    case VK_FORMAT_D16_UNORM:
    case VK_FORMAT_X8_D24_UNORM_PACK32:
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_D16_UNORM_S8_UINT:
    case VK_FORMAT_D24_UNORM_S8_UINT:
    case VK_FORMAT_D32_SFLOAT_S8_UINT:
        return true;
    default:
        return false;
    }
}

bool has_stencil_component(VkFormat format) noexcept {
    switch (format) {
    case VK_FORMAT_S8_UINT:
    case VK_FORMAT_D16_UNORM_S8_UINT:
    case VK_FORMAT_D24_UNORM_S8_UINT:
    case VK_FORMAT_D32_SFLOAT_S8_UINT:
        return true;
    default:
        return false;
    }
}

VkImageAspectFlags format_aspect(VkFormat format) noexcept {
    if (format == VK_FORMAT_S8_UINT) {
        return VK_IMAGE_ASPECT_STENCIL_BIT;
    }
    VkImageAspectFlags aspect = 0;
    if (is_depth_format(format)) {
        aspect |= VK_IMAGE_ASPECT_DEPTH_BIT;
    }
    if (has_stencil_component(format)) {
        aspect |= VK_IMAGE_ASPECT_STENCIL_BIT;
    }
    return aspect != 0 ? aspect : VkImageAspectFlags{VK_IMAGE_ASPECT_COLOR_BIT};
}

} // namespace ramus::engine
