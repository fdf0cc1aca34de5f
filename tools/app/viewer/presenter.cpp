#include "tools/app/viewer/presenter.h"

#if defined(RAMUS_HAVE_VIEWER)

#include "engine/core/error.h"
#include "engine/vulkan/context.h"
#include "tools/app/viewer/window.h"

#include <cstring>

namespace ramus::app::viewer {
namespace {

void image_barrier(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to,
                   VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                   VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access) {
    VkImageMemoryBarrier2 b{};
    b.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2;
    b.srcStageMask = src_stage;
    b.srcAccessMask = src_access;
    b.dstStageMask = dst_stage;
    b.dstAccessMask = dst_access;
    b.oldLayout = from;
    b.newLayout = to;
    b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkDependencyInfo dep{};
    dep.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO;
    dep.imageMemoryBarrierCount = 1;
    dep.pImageMemoryBarriers = &b;
    vkCmdPipelineBarrier2(cmd, &dep);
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

Presenter::Presenter(engine::Context& context, Window& window, bool vsync)
    : context_(context), window_(window),
      swapchain_(context, context.surface(), window.framebuffer_size(), vsync), vsync_(vsync) {
    VkDevice device = context_.device();
    for (FrameSlot& s : slots_) {
        VkCommandPoolCreateInfo pool{};
        pool.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
        pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
        pool.queueFamilyIndex = context_.queue_family();
        VkCommandPool p = VK_NULL_HANDLE;
        RAMUS_VK_CHECK(vkCreateCommandPool(device, &pool, nullptr, &p));
        s.pool = engine::UniqueCommandPool(device, p);
        VkCommandBufferAllocateInfo alloc{};
        alloc.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
        alloc.commandPool = p;
        alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        alloc.commandBufferCount = 1;
        RAMUS_VK_CHECK(vkAllocateCommandBuffers(device, &alloc, &s.cmd));
        VkFenceCreateInfo fence{};
        fence.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
        fence.flags = VK_FENCE_CREATE_SIGNALED_BIT;
        VkFence f = VK_NULL_HANDLE;
        RAMUS_VK_CHECK(vkCreateFence(device, &fence, nullptr, &f));
        s.fence = engine::UniqueFence(device, f);
        VkSemaphoreCreateInfo sem{};
        sem.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
        VkSemaphore sm = VK_NULL_HANDLE;
        RAMUS_VK_CHECK(vkCreateSemaphore(device, &sem, nullptr, &sm));
        s.image_available = engine::UniqueSemaphore(device, sm);
    }
    create_render_pass();
    create_per_image();
}

Presenter::~Presenter() {
    wait_idle();
}

void Presenter::wait_idle() {
    vkDeviceWaitIdle(context_.device());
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
    // The barrier before the pass makes the copy visible; this orders the attachment work after
    // it and the final transition after the UI draws.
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

bool Presenter::present(std::span<const std::uint8_t> rgba,
                        const std::function<void(VkCommandBuffer)>& ui, ScreenshotPoint shot,
                        Screenshot* out) {
    if (!swapchain_.valid()) {
        return false;
    }
    const VkExtent2D extent = swapchain_.extent();
    const VkDeviceSize bytes = VkDeviceSize{extent.width} * extent.height * 4;
    if (rgba.size() != bytes) {
        throw engine::Error("presented frame size does not match the swapchain");
    }
    VkDevice device = context_.device();
    FrameSlot& s = slots_[slot_];
    VkFence fence = s.fence.get();
    RAMUS_VK_CHECK(vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX));

    std::uint32_t index = 0;
    if (swapchain_.acquire(s.image_available.get(), index) == engine::AcquireStatus::out_of_date) {
        return false; // the semaphore was not signalled: the slot stays usable
    }
    RAMUS_VK_CHECK(vkResetFences(device, 1, &fence));

    if (!s.staging || s.staging.size() != bytes) {
        s.staging = engine::Buffer();
        s.staging = engine::Buffer(context_, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                   engine::MemoryUsage::Upload);
    }
    const bool bgra = swapchain_.format() == VK_FORMAT_B8G8R8A8_UNORM;
    copy_swizzled(s.staging.mapped(), rgba.data(), extent.width * std::size_t{extent.height}, bgra);
    if (shot != ScreenshotPoint::none && (!screenshot_ || screenshot_.size() != bytes)) {
        screenshot_ = engine::Buffer();
        screenshot_ = engine::Buffer(context_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                     engine::MemoryUsage::Readback);
    }

    VkCommandBuffer cmd = s.cmd;
    RAMUS_VK_CHECK(vkResetCommandBuffer(cmd, 0));
    VkCommandBufferBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    RAMUS_VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
    VkImage image = swapchain_.image(index);
    // Waits on the acquire semaphore at the copy stage (see the submit below).
    image_barrier(cmd, image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                  kCopy, VK_ACCESS_2_NONE, kCopy, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent.width, extent.height, 1};
    vkCmdCopyBufferToImage(cmd, s.staging.handle(), image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                           &region);
    if (shot == ScreenshotPoint::before_ui) {
        image_barrier(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                      VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kCopy, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                      kCopy, VK_ACCESS_2_TRANSFER_READ_BIT);
        vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               screenshot_.handle(), 1, &region);
        image_barrier(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                      VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kCopy, VK_ACCESS_2_NONE, kColour,
                      VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT |
                          VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    } else {
        image_barrier(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                      VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kCopy,
                      VK_ACCESS_2_TRANSFER_WRITE_BIT, kColour,
                      VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT |
                          VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    }
    VkRenderPassBeginInfo rp{};
    rp.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
    rp.renderPass = render_pass_.get();
    rp.framebuffer = framebuffers_.at(index).get();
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
    RAMUS_VK_CHECK(vkEndCommandBuffer(cmd));

    VkSemaphoreSubmitInfo wait{};

    wait.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO;
    wait.semaphore = s.image_available.get();
    wait.stageMask = kCopy;
    VkSemaphoreSubmitInfo signal{};
    signal.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO;
    signal.semaphore = render_finished_.at(index).get();
    signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkCommandBufferSubmitInfo cb{};
    cb.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO;
    cb.commandBuffer = cmd;
    VkSubmitInfo2 submit{};
    submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2;
    submit.waitSemaphoreInfoCount = 1;
    submit.pWaitSemaphoreInfos = &wait;
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cb;
    submit.signalSemaphoreInfoCount = 1;
    submit.pSignalSemaphoreInfos = &signal;
    RAMUS_VK_CHECK(vkQueueSubmit2(context_.queue(), 1, &submit, fence));
    const engine::AcquireStatus presented =
        swapchain_.present(context_.queue(), render_finished_.at(index).get(), index);
    slot_ = (slot_ + 1) % kFramesInFlight;

    if (shot != ScreenshotPoint::none && out) {
        RAMUS_VK_CHECK(vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX));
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
    return true;
}

} // namespace ramus::app::viewer
#endif // RAMUS_HAVE_VIEWER
