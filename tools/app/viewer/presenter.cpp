#include "tools/app/viewer/presenter.h"

#if defined(RAMUS_HAVE_VIEWER)

#include "engine/core/error.h"
#include "engine/vulkan/barriers.h"
#include "engine/vulkan/context.h"
#include "tools/app/viewer/window.h"

#include <cstring>

namespace ramus::app::viewer {
namespace {

void image_barrier(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to,
                   VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                   VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access) {
    engine::cmd_transition(cmd, {image, VK_IMAGE_ASPECT_COLOR_BIT, from, to, src_stage, src_access,
                                 dst_stage, dst_access});
}

void copy_swizzled(std::byte* dst, const std::uint8_t* src, std::size_t pixels, bool bgra) {
    if (!bgra) {
        std::memcpy(dst, src, pixels * 4);
        return;
    }
    auto* d = reinterpret_cast<std::uint8_t*>(dst);
    for (std::size_t i = 0; i < pixels; ++i) {
        d[4 * i + 0] = src[4 * i + 2];
        d[4 * i + 1] = src[4 * i + 1];
        d[4 * i + 2] = src[4 * i + 0];
        d[4 * i + 3] = src[4 * i + 3];
    }
}

constexpr VkPipelineStageFlags2 kCopy = VK_PIPELINE_STAGE_2_COPY_BIT;
constexpr VkPipelineStageFlags2 kColour = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;

} // namespace

Presenter::Presenter(engine::Context& context, Window& window, bool vsync, engine::FrameLoop& loop)
    : context_(context), window_(window), loop_(loop),
      swapchain_(context, context.surface(), window.framebuffer_size(), vsync), vsync_(vsync) {
    VkDevice device = context_.device();
    for (engine::UniqueSemaphore& sem : image_available_) {
        VkSemaphoreCreateInfo info{};
        info.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
        VkSemaphore sm = VK_NULL_HANDLE;
        RAMUS_VK_CHECK(vkCreateSemaphore(device, &info, nullptr, &sm));
        sem = engine::UniqueSemaphore(device, sm);
    }
    create_render_pass();
    create_per_image();
}

Presenter::~Presenter() {
    wait_idle();
}

void Presenter::wait_idle() {
    loop_.wait_idle();
    vkDeviceWaitIdle(context_.device()); // presentation may still read an image
}

void Presenter::create_render_pass() {
    VkAttachmentDescription colour{};
    colour.format = swapchain_.valid() ? swapchain_.format() : VK_FORMAT_B8G8R8A8_UNORM;
    colour.samples = VK_SAMPLE_COUNT_1_BIT;
    colour.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD; // the frame copied in stays under the UI
    colour.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    colour.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    colour.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    colour.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    colour.finalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
    VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &ref;
    // The graph's final barrier makes the blit visible to colour-attachment access; this orders
    // the attachment work after it and the final transition after the UI draws.
    VkSubpassDependency deps[2]{};
    deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
    deps[0].dstSubpass = 0;
    deps[0].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    deps[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    deps[0].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    deps[0].dstAccessMask =
        VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    deps[1].srcSubpass = 0;
    deps[1].dstSubpass = VK_SUBPASS_EXTERNAL;
    deps[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    deps[1].dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
    deps[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    deps[1].dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    VkRenderPassCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO;
    info.attachmentCount = 1;
    info.pAttachments = &colour;
    info.subpassCount = 1;
    info.pSubpasses = &subpass;
    info.dependencyCount = 2;
    info.pDependencies = deps;
    VkRenderPass rp = VK_NULL_HANDLE;
    RAMUS_VK_CHECK(vkCreateRenderPass(context_.device(), &info, nullptr, &rp));
    render_pass_ = UniqueRenderPass(context_.device(), rp);
}

void Presenter::create_per_image() {
    VkDevice device = context_.device();
    framebuffers_.clear();
    render_finished_.clear();
    if (!swapchain_.valid()) {
        return;
    }
    for (std::uint32_t i = 0; i < swapchain_.image_count(); ++i) {
        VkImageView view = swapchain_.view(i);
        VkFramebufferCreateInfo fb{};
        fb.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
        fb.renderPass = render_pass_.get();
        fb.attachmentCount = 1;
        fb.pAttachments = &view;
        fb.width = swapchain_.extent().width;
        fb.height = swapchain_.extent().height;
        fb.layers = 1;
        VkFramebuffer f = VK_NULL_HANDLE;
        RAMUS_VK_CHECK(vkCreateFramebuffer(device, &fb, nullptr, &f));
        framebuffers_.emplace_back(device, f);
        VkSemaphoreCreateInfo sem{};
        sem.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
        VkSemaphore s = VK_NULL_HANDLE;
        RAMUS_VK_CHECK(vkCreateSemaphore(device, &sem, nullptr, &s));
        render_finished_.emplace_back(device, s);
    }
}

bool Presenter::sync_size(bool force) {
    const VkExtent2D fb = window_.framebuffer_size();
    const VkExtent2D cur = swapchain_.extent();
    if (!force && fb.width == cur.width && fb.height == cur.height && swapchain_.valid()) {
        return false;
    }
    if (fb.width == 0 || fb.height == 0) {
        if (swapchain_.valid()) {
            wait_idle();
            framebuffers_.clear();
            render_finished_.clear();
            swapchain_.recreate(fb, vsync_);
        }
        return false;
    }
    wait_idle();
    framebuffers_.clear();
    render_finished_.clear();
    swapchain_.recreate(fb, vsync_);
    create_per_image();
    return true;
}

void Presenter::set_vsync(bool on) {
    if (on == vsync_) {
        return;
    }
    vsync_ = on;
    wait_idle();
    framebuffers_.clear();
    render_finished_.clear();
    swapchain_.recreate(window_.framebuffer_size(), vsync_);
    create_per_image();
}

std::optional<AcquiredImage> Presenter::acquire() {
    if (!swapchain_.valid()) {
        return std::nullopt;
    }
    // The slot's semaphore was waited on by the slot's previous frame: reuse it once that
    // frame finished.
    const std::uint32_t slot = loop_.next_slot();
    loop_.wait(loop_.slot(slot).frame);
    AcquiredImage out;
    VkSemaphore available = image_available_[slot].get();
    if (swapchain_.acquire(available, out.index) == engine::AcquireStatus::out_of_date) {
        return std::nullopt; // the semaphore was not signalled: it stays usable
    }
    out.target.image = swapchain_.image(out.index);
    out.target.format = swapchain_.format();
    out.target.extent = swapchain_.extent();
    out.target.initial_stages = kCopy;
    out.sync.wait = available;
    out.sync.wait_stages = kCopy; // the graph's blit (and its layout transition) waits for it
    out.sync.signal = render_finished_.at(out.index).get();
    return out;
}

void Presenter::record_ui(VkCommandBuffer cmd, const AcquiredImage& acquired,
                          const std::function<void(VkCommandBuffer)>& ui, ScreenshotPoint shot) {
    const VkExtent2D extent = swapchain_.extent();
    const VkDeviceSize bytes = VkDeviceSize{extent.width} * extent.height * 4;
    if (shot != ScreenshotPoint::none && (!screenshot_ || screenshot_.size() != bytes)) {
        loop_.wait_idle(); // an earlier screenshot's frame may still write the buffer
        screenshot_ = engine::Buffer();
        screenshot_ = engine::Buffer(context_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                     engine::MemoryUsage::Readback);
    }
    VkImage image = acquired.target.image;
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent.width, extent.height, 1};
    const VkAccessFlags2 attachment =
        VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
    if (shot == ScreenshotPoint::before_ui) {
        image_barrier(cmd, image, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                      VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kColour, attachment, kCopy,
                      VK_ACCESS_2_TRANSFER_READ_BIT);
        vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               screenshot_.handle(), 1, &region);
        image_barrier(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                      VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kCopy, VK_ACCESS_2_NONE, kColour,
                      attachment);
    }
    VkRenderPassBeginInfo rp{};
    rp.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
    rp.renderPass = render_pass_.get();
    rp.framebuffer = framebuffers_.at(acquired.index).get();
    rp.renderArea = {{0, 0}, extent};
    vkCmdBeginRenderPass(cmd, &rp, VK_SUBPASS_CONTENTS_INLINE);
    if (ui) {
        ui(cmd);
    }
    vkCmdEndRenderPass(cmd);
    if (shot == ScreenshotPoint::after_ui) {
        image_barrier(cmd, image, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                      VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kColour,
                      VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, kCopy, VK_ACCESS_2_TRANSFER_READ_BIT);
        vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               screenshot_.handle(), 1, &region);
        image_barrier(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                      VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, kCopy, VK_ACCESS_2_NONE,
                      VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE);
    }
    if (shot != ScreenshotPoint::none) {
        engine::cmd_memory_barrier(cmd, kCopy, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                   VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    }
}

void Presenter::present(const AcquiredImage& acquired, std::uint64_t frame, ScreenshotPoint shot,
                        Screenshot* out) {
    const engine::AcquireStatus presented =
        swapchain_.present(context_.queue(), acquired.sync.signal, acquired.index);
    if (shot != ScreenshotPoint::none && out) {
        loop_.wait(frame);
        const VkExtent2D extent = swapchain_.extent();
        const VkDeviceSize bytes = VkDeviceSize{extent.width} * extent.height * 4;
        const bool bgra = swapchain_.format() == VK_FORMAT_B8G8R8A8_UNORM;
        out->width = extent.width;
        out->height = extent.height;
        out->rgba.resize(bytes);
        const auto* src = reinterpret_cast<const std::uint8_t*>(screenshot_.mapped());
        copy_swizzled(reinterpret_cast<std::byte*>(out->rgba.data()), src,
                      extent.width * std::size_t{extent.height}, bgra);
    }
    if (presented != engine::AcquireStatus::ok) {
        sync_size(true);
    }
}

} // namespace ramus::app::viewer
#endif // RAMUS_HAVE_VIEWER
