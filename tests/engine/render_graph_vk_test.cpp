// Render graph end to end on the Vulkan device (lavapipe in CI) with validation and
// synchronization validation: a transfer-only ping-pong (upload -> shifted copies -> readback)
// whose result shows that the planned order, layouts and barriers are right, recorded twice per
// submission (so the frame-to-frame barriers are exercised) and again after a resize.
#include "tests/engine/vk_test_fixture.h"

#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "engine/graph/render_graph.h"
#include "engine/vulkan/buffer.h"
#include "engine/vulkan/graph_backend.h"

namespace ramus::engine {
namespace {

class RenderGraphVk : public test::VulkanTest {
protected:
    void release_resources() override {
        graph_.reset();
        backend_.reset();
        upload_ = {};
        readback_ = {};
    }

    std::uint32_t pattern(std::uint32_t x, std::uint32_t y) const { return 7 + x + 1000 * y; }

    // Declares: upload -> pp image 0, `steps` copies each shifting the picture one pixel to the
    // right (ping-pong), readback of the latest image. Returns which image holds the result.
    std::uint32_t declare(VkExtent2D extent, std::uint32_t steps) {
        graph_->reset();
        const VkDeviceSize bytes = VkDeviceSize{extent.width} * extent.height * 4;
        upload_ = Buffer(context(), bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUsage::Upload);
        readback_ =
            Buffer(context(), bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback);
        std::vector<std::uint32_t> texels(std::size_t{extent.width} * extent.height);
        for (std::uint32_t y = 0; y < extent.height; ++y) {
            for (std::uint32_t x = 0; x < extent.width; ++x) {
                texels[std::size_t{y} * extent.width + x] = pattern(x, y);
            }
        }
        upload_.write(std::as_bytes(std::span(texels)));
        std::memset(readback_.mapped(), 0, bytes);

        ImportedBuffer up;
        up.buffer = upload_.handle();
        up.size = bytes;
        up.initial = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT,
                      VK_ACCESS_2_HOST_WRITE_BIT};
        ImportedBuffer down;
        down.buffer = readback_.handle();
        down.size = bytes;
        // Frames are recorded back to back without a fence in between, so the frame starts after
        // the previous frame's copy into this buffer.
        down.initial = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                        VK_ACCESS_2_TRANSFER_WRITE_BIT};
        down.final = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT,
                      VK_ACCESS_2_HOST_READ_BIT};
        const BufferHandle src = graph_->import_buffer("upload", up);
        const BufferHandle dst = graph_->import_buffer("readback", down);
        PingPong pp = graph_->create_ping_pong("pp", ImageDesc::frame_relative(VK_FORMAT_R32_UINT));

        const auto full_copy = [](VkExtent2D e) {
            VkBufferImageCopy region{};
            region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            region.imageExtent = {e.width, e.height, 1};
            return region;
        };
        // Execute callbacks need the handles setup produces: the Data variant of add_pass.
        struct Copy {
            BufferHandle buffer;
            ImageHandle from, to;
        };
        graph_->add_pass<Copy>(
            "upload", PassKind::Transfer,
            [&](PassBuilder& b, Copy& d) {
                d.buffer = b.read(src, Access::TransferSrc);
                d.to = b.write(pp.target(), Access::TransferDst);
                pp.advance(d.to);
            },
            [full_copy](PassContext& ctx, const Copy& d) {
                const VkBufferImageCopy region = full_copy(ctx.image_extent(d.to));
                vkCmdCopyBufferToImage(ctx.command_buffer(), ctx.buffer(d.buffer), ctx.image(d.to),
                                       ctx.image_layout(d.to), 1, &region);
            });
        for (std::uint32_t i = 0; i < steps; ++i) {
            graph_->add_pass<Copy>(
                "shift " + std::to_string(i), PassKind::Transfer,
                [&](PassBuilder& b, Copy& d) {
                    d.from = b.read(pp.current(), Access::TransferSrc);
                    d.to = b.write(pp.target(), Access::TransferDst);
                    pp.advance(d.to);
                },
                [](PassContext& ctx, const Copy& d) {
                    const VkExtent2D e = ctx.image_extent(d.from);
                    VkImageCopy region{};
                    region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
                    region.dstSubresource = region.srcSubresource;
                    region.dstOffset = {1, 0, 0};
                    region.extent = {e.width - 1, e.height, 1};
                    vkCmdCopyImage(ctx.command_buffer(), ctx.image(d.from),
                                   ctx.image_layout(d.from), ctx.image(d.to),
                                   ctx.image_layout(d.to), 1, &region);
                });
        }
        graph_->add_pass<Copy>(
            "readback", PassKind::Transfer,
            [&](PassBuilder& b, Copy& d) {
                d.from = b.read(pp.current(), Access::TransferSrc);
                d.buffer = b.write(dst, Access::TransferDst);
            },
            [full_copy](PassContext& ctx, const Copy& d) {
                const VkBufferImageCopy region = full_copy(ctx.image_extent(d.from));
                vkCmdCopyImageToBuffer(ctx.command_buffer(), ctx.image(d.from),
                                       ctx.image_layout(d.from), ctx.buffer(d.buffer), 1, &region);
            });
        graph_->compile(extent);
        return pp.latest_index();
    }

    // Columns x >= steps hold the pattern shifted right by `steps`.
    void expect_shifted(VkExtent2D extent, std::uint32_t steps) {
        const auto* out = reinterpret_cast<const std::uint32_t*>(readback_.mapped());
        std::size_t wrong = 0;
        for (std::uint32_t y = 0; y < extent.height; ++y) {
            for (std::uint32_t x = steps; x < extent.width; ++x) {
                wrong += out[std::size_t{y} * extent.width + x] != pattern(x - steps, y);
            }
        }
        EXPECT_EQ(wrong, 0u);
    }

    std::unique_ptr<VulkanGraphBackend> backend_;
    std::unique_ptr<RenderGraph> graph_;
    Buffer upload_;
    Buffer readback_;
};

TEST_F(RenderGraphVk, TransferPingPongIsCorrectAndValidationClean) {
    backend_ = std::make_unique<VulkanGraphBackend>(context());
    graph_ = std::make_unique<RenderGraph>(*backend_);
    const VkExtent2D first{64, 48};
    EXPECT_EQ(declare(first, 5), 1u); // upload + 5 copies = 6 writes: image 1 is the latest
    // Two frames in one submission: the second frame's first uses wait for the first frame.
    context().submit_once([&](VkCommandBuffer cmd) {
        graph_->execute(cmd);
        graph_->execute(cmd);
    });
    expect_shifted(first, 5);
    EXPECT_EQ(backend_->live_images(), 2u);

    // Resize (and an even number of steps): the pair is re-created at the new size.
    const VkExtent2D second{80, 40};
    EXPECT_EQ(declare(second, 4), 0u);
    EXPECT_EQ(graph_->image_extent(ImageHandle{2, 0}).width, 80u);
    context().submit_once([&](VkCommandBuffer cmd) { graph_->execute(cmd); });
    expect_shifted(second, 4);
    EXPECT_EQ(backend_->live_images(), 2u);
}

} // namespace
} // namespace ramus::engine
