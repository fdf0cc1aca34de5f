// Render graph end to end on the Vulkan device (lavapipe in CI) with validation and
// synchronization validation: a transfer-only ping-pong (upload -> shifted copies -> readback)
// whose result shows that the planned order, layouts and barriers are right, recorded twice per
// submission (so the frame-to-frame barriers are exercised) and again after a resize.
#include "tests/engine/vk_test_fixture.h"

#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <vector>

#include "engine/core/error.h"

#include "engine/graph/render_graph.h"
#include "engine/vulkan/buffer.h"
#include "engine/vulkan/graph_backend.h"

namespace ramus::engine {
namespace {

// A GraphBackend with memory aliasing written against raw Vulkan (the engine's backend does not
// alias yet): checks the graph's aliasing placement and barriers under validation.
class RawAliasingBackend : public GraphBackend {
public:
    explicit RawAliasingBackend(Context& context) : context_(context) {}
    ~RawAliasingBackend() override { EXPECT_EQ(live_, 0) << "graph leaked physical resources"; }

    bool supports_aliasing() const override { return true; }

    VkMemoryRequirements image_memory_requirements(const PhysicalImageDesc& desc) override {
        const VkImageCreateInfo info = image_info(desc);
        VkDeviceImageMemoryRequirements query{};
        query.sType = VK_STRUCTURE_TYPE_DEVICE_IMAGE_MEMORY_REQUIREMENTS;
        query.pCreateInfo = &info;
        VkMemoryRequirements2 out{};
        out.sType = VK_STRUCTURE_TYPE_MEMORY_REQUIREMENTS_2;
        vkGetDeviceImageMemoryRequirements(context_.device(), &query, &out);
        return out.memoryRequirements;
    }
    GraphMemory allocate_memory(const VkMemoryRequirements& req) override {
        VkMemoryAllocateInfo info{};
        info.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
        info.allocationSize = req.size;
        info.memoryTypeIndex = memory_type(req.memoryTypeBits);
        GraphMemory m;
        RAMUS_VK_CHECK(vkAllocateMemory(context_.device(), &info, nullptr, &m.memory));
        m.size = req.size;
        ++live_;
        ++allocations;
        return m;
    }
    void free_memory(const GraphMemory& memory) override {
        vkFreeMemory(context_.device(), memory.memory, nullptr);
        --live_;
    }
    PhysicalImage create_aliased_image(const PhysicalImageDesc& desc, const GraphMemory& memory,
                                       VkDeviceSize offset) override {
        const VkImageCreateInfo info = image_info(desc);
        PhysicalImage out;
        RAMUS_VK_CHECK(vkCreateImage(context_.device(), &info, nullptr, &out.image));
        RAMUS_VK_CHECK(vkBindImageMemory(context_.device(), out.image, memory.memory, offset));
        constexpr VkImageUsageFlags kViewUsage =
            VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
            VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT |
            VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT;
        context_.set_debug_name(VK_OBJECT_TYPE_IMAGE, reinterpret_cast<std::uint64_t>(out.image),
                                desc.debug_name);
        ++live_;
        if ((desc.usage & kViewUsage) == 0) {
            return out; // transfer-only images cannot have a view
        }
        VkImageViewCreateInfo view{};
        view.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
        view.image = out.image;
        view.viewType = VK_IMAGE_VIEW_TYPE_2D;
        view.format = desc.format;
        view.subresourceRange = {desc.aspect, 0, desc.mip_levels, 0, desc.array_layers};
        RAMUS_VK_CHECK(vkCreateImageView(context_.device(), &view, nullptr, &out.view));
        return out;
    }
    PhysicalImage create_image(const PhysicalImageDesc& desc) override {
        const GraphMemory memory = allocate_memory(image_memory_requirements(desc));
        PhysicalImage out = create_aliased_image(desc, memory, 0);
        own_memory_.emplace(out.image, memory);
        return out;
    }
    void destroy_image(const PhysicalImage& image) override {
        if (image.view != VK_NULL_HANDLE) {
            vkDestroyImageView(context_.device(), image.view, nullptr);
        }
        vkDestroyImage(context_.device(), image.image, nullptr);
        --live_;
        if (auto it = own_memory_.find(image.image); it != own_memory_.end()) {
            free_memory(it->second);
            own_memory_.erase(it);
        }
    }
    PhysicalBuffer create_buffer(const PhysicalBufferDesc&) override {
        ADD_FAILURE() << "no transient buffers in these tests";
        return {};
    }
    void destroy_buffer(const PhysicalBuffer&) override {}

    int allocations = 0;

private:
    static VkImageCreateInfo image_info(const PhysicalImageDesc& desc) {
        VkImageCreateInfo info{};
        info.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO;
        info.imageType = VK_IMAGE_TYPE_2D;
        info.format = desc.format;
        info.extent = {desc.extent.width, desc.extent.height, 1};
        info.mipLevels = desc.mip_levels;
        info.arrayLayers = desc.array_layers;
        info.samples = VK_SAMPLE_COUNT_1_BIT;
        info.tiling = VK_IMAGE_TILING_OPTIMAL;
        info.usage = desc.usage;
        info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
        info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
        return info;
    }
    std::uint32_t memory_type(std::uint32_t bits) const {
        VkPhysicalDeviceMemoryProperties props;
        vkGetPhysicalDeviceMemoryProperties(context_.physical_device(), &props);
        for (std::uint32_t i = 0; i < props.memoryTypeCount; ++i) {
            if ((bits & (1u << i)) != 0 &&
                (props.memoryTypes[i].propertyFlags & VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT) != 0) {
                return i;
            }
        }
        throw VulkanError("no device-local memory type for an aliased image");
    }

    Context& context_;
    std::map<VkImage, GraphMemory> own_memory_;
    int live_ = 0;
};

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
    // staged: the upload goes through an R32_SFLOAT staging image first (live for two passes),
    // whose memory the second ping-pong image can alias.
    std::uint32_t declare(VkExtent2D extent, std::uint32_t steps, bool staged = false) {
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
        ImageHandle staging =
            graph_->create_image("staging", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
        graph_->add_pass<Copy>(
            "upload", PassKind::Transfer,
            [&](PassBuilder& b, Copy& d) {
                d.buffer = b.read(src, Access::TransferSrc);
                if (staged) {
                    d.to = staging = b.write(staging, Access::TransferDst);
                } else {
                    d.to = b.write(pp.target(), Access::TransferDst);
                    pp.advance(d.to);
                }
            },
            [full_copy](PassContext& ctx, const Copy& d) {
                const VkBufferImageCopy region = full_copy(ctx.image_extent(d.to));
                vkCmdCopyBufferToImage(ctx.command_buffer(), ctx.buffer(d.buffer), ctx.image(d.to),
                                       ctx.image_layout(d.to), 1, &region);
            });
        if (staged) {
            graph_->add_pass<Copy>(
                "unstage", PassKind::Transfer,
                [&](PassBuilder& b, Copy& d) {
                    d.from = b.read(staging, Access::TransferSrc);
                    d.to = b.write(pp.target(), Access::TransferDst);
                    pp.advance(d.to);
                },
                [](PassContext& ctx, const Copy& d) {
                    const VkExtent2D e = ctx.image_extent(d.from);
                    VkImageCopy region{};
                    region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
                    region.dstSubresource = region.srcSubresource;
                    region.extent = {e.width, e.height, 1};
                    vkCmdCopyImage(ctx.command_buffer(), ctx.image(d.from),
                                   ctx.image_layout(d.from), ctx.image(d.to),
                                   ctx.image_layout(d.to), 1, &region);
                });
        }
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

    std::unique_ptr<GraphBackend> backend_;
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
    EXPECT_EQ(static_cast<VulkanGraphBackend&>(*backend_).live_images(), 2u);

    // Resize (and an even number of steps): the pair is re-created at the new size.
    const VkExtent2D second{80, 40};
    EXPECT_EQ(declare(second, 4), 0u);
    EXPECT_EQ(graph_->image_extent(ImageHandle{2, 0}).width, 80u); // pp[0]
    context().submit_once([&](VkCommandBuffer cmd) { graph_->execute(cmd); });
    expect_shifted(second, 4);
    EXPECT_EQ(static_cast<VulkanGraphBackend&>(*backend_).live_images(), 2u);
}

TEST_F(RenderGraphVk, AliasedImagesKeepTheirContentAndAreValidationClean) {
    auto backend = std::make_unique<RawAliasingBackend>(context());
    RawAliasingBackend& raw = *backend;
    backend_ = std::move(backend);
    graph_ = std::make_unique<RenderGraph>(*backend_);
    const VkExtent2D extent{64, 48};
    // upload -> staging; unstage: staging -> pp[0]; shifts from step 0 on write pp[1] into the
    // memory staging used.
    EXPECT_EQ(declare(extent, 3, true), 1u);
    ASSERT_TRUE(graph_->memory_aliasing_active());
    EXPECT_EQ(graph_->memory_block_count(), 2u);
    EXPECT_EQ(raw.allocations, 2);
    const PlannedPass* shift0 = nullptr;
    for (const PlannedPass& p : graph_->plan()) {
        shift0 = p.name == "shift 0" ? &p : shift0;
    }
    ASSERT_NE(shift0, nullptr);
    ASSERT_EQ(shift0->barriers.memory_resources.size(), 1u);
    EXPECT_EQ(shift0->barriers.memory_resources[0], "pp[1]");
    context().submit_once([&](VkCommandBuffer cmd) {
        graph_->execute(cmd);
        graph_->execute(cmd);
    });
    expect_shifted(extent, 3);
}

} // namespace
} // namespace ramus::engine
