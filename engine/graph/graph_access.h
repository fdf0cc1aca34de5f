#pragma once
// How a pass uses a resource, and the synchronization2 stage/access/layout/usage each use implies.
// The mapping is the single source of truth for barrier planning and usage derivation.
#include <string_view>

#include <vulkan/vulkan.h>

namespace ramus::engine {

/// The queue work a pass records. All kinds run on the one graphics+compute+transfer queue.
enum class PassKind { Graphics, Compute, Transfer };

/// A declared use of an image or buffer by a pass.
enum class Access {
    Sampled,                 ///< image: sampled/texelFetch in a shader (SHADER_READ_ONLY_OPTIMAL)
    StorageRead,             ///< image or buffer: storage load (GENERAL for images)
    StorageWrite,            ///< image or buffer: storage store (GENERAL)
    StorageReadWrite,        ///< image or buffer: load and store, atomics (GENERAL)
    ColorAttachment,         ///< image: colour attachment write (and load/blend read)
    DepthAttachment,         ///< image: depth test and write
    DepthAttachmentReadOnly, ///< image: depth test without write
    TransferSrc,             ///< image or buffer: copy/blit source
    TransferDst,             ///< image or buffer: copy/blit/clear/fill destination
    Indirect,                ///< buffer: indirect draw/dispatch arguments
    Vertex,                  ///< buffer: vertex attributes
    Index,                   ///< buffer: indices
    Uniform,                 ///< buffer: uniform block
};

/// True for accesses that modify the resource (and so produce a new version).
bool is_write_access(Access access) noexcept;

/// True when the access is legal on an image (false: buffer only, e.g. Vertex).
bool is_image_access(Access access) noexcept;

/// True when the access is legal on a buffer (false: image only, e.g. Sampled).
bool is_buffer_access(Access access) noexcept;

/// Lower-case name for messages and graphviz labels, e.g. "storage write".
std::string_view access_name(Access access) noexcept;

/// Lower-case name of a pass kind: "graphics", "compute", "transfer".
std::string_view pass_kind_name(PassKind kind) noexcept;

/// What an access means to Vulkan. stages/access are the dst masks of a barrier before the use;
/// write_access is the subset that a later barrier must make available (0 for reads).
struct AccessInfo {
    VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 access = VK_ACCESS_2_NONE;
    VkAccessFlags2 write_access = VK_ACCESS_2_NONE;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED; ///< images only
    VkImageUsageFlags image_usage = 0;
    VkBufferUsageFlags buffer_usage = 0;
};

/// Resolves an access by a pass of the given kind. Shader accesses use the pass kind's shader
/// stage (compute: COMPUTE_SHADER; graphics: FRAGMENT_SHADER, VERTEX|FRAGMENT for Uniform)
/// unless shader_stages is non-zero. depth_format selects depth layouts for attachments
/// (DEPTH_ATTACHMENT_OPTIMAL, or DEPTH_STENCIL_* when has_stencil). Throws GraphError (naming
/// the access and kind) when the access is impossible for the kind, e.g. ColorAttachment in a
/// compute pass or Sampled in a transfer pass.
AccessInfo resolve_access(Access access, PassKind kind, bool is_image,
                          VkPipelineStageFlags2 shader_stages = 0, bool has_stencil = false);

/// True for depth/stencil formats (D16, D32, D24S8, ...).
bool is_depth_format(VkFormat format) noexcept;
/// True for formats with a stencil aspect.
bool has_stencil_component(VkFormat format) noexcept;
/// The aspect mask of the whole image for a format (COLOR, DEPTH, DEPTH|STENCIL).
VkImageAspectFlags format_aspect(VkFormat format) noexcept;

} // namespace ramus::engine
