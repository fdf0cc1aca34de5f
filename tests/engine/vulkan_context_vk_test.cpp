// engine/vulkan: context creation under validation, the block sub-allocator, buffer and image
// round trips, timestamps, and a deliberate validation error being counted.
#include "tests/engine/vk_test_fixture.h"

#include "engine/core/error.h"
#include "engine/vulkan/barriers.h"
#include "engine/vulkan/buffer.h"
#include "engine/vulkan/image.h"
#include "engine/vulkan/timestamps.h"
#include "engine/vulkan/transfer.h"

#include <cstdlib>
#include <cstring>
#include <numeric>
#include <vector>

using ramus::engine::Buffer;
using ramus::engine::Image;
using ramus::engine::MemoryUsage;

namespace {
class VulkanContext : public ramus::test::VulkanTest {};

std::span<const std::byte> as_bytes_of(const std::vector<std::uint32_t>& v) {
    return std::as_bytes(std::span(v));
}
} // namespace

TEST_F(VulkanContext, CreatesDeviceWithValidation) {
    EXPECT_TRUE(context().validation_enabled());
    EXPECT_NE(context().device(), VK_NULL_HANDLE);
    EXPECT_NE(context().queue(), VK_NULL_HANDLE);
    EXPECT_FALSE(context().device_name().empty());
    EXPECT_GE(context().properties().apiVersion, VK_API_VERSION_1_3);
}

TEST_F(VulkanContext, DeviceOverrideByNameSubstring) {
    // The chosen device's own name (any case) selects it again; a nonsense name is a clear error.
    std::string name = context().device_name();
    for (char& c : name) {
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    }
    ramus::engine::Context again(ramus::engine::ContextConfig{}.device(name));
    EXPECT_EQ(again.device_name(), context().device_name());
    try {
        ramus::engine::Context none(ramus::engine::ContextConfig{}.device("no-such-gpu-xyz"));
        FAIL() << "no throw";
    } catch (const ramus::engine::VulkanError& e) {
        EXPECT_NE(std::string(e.what()).find("no-such-gpu-xyz"), std::string::npos);
    }
}

TEST_F(VulkanContext, AllocatorSubAllocatesFromOneBlock) {
    auto& allocator = context().allocator();
    const auto before = allocator.stats();
    std::vector<Buffer> buffers;
    for (int i = 0; i < 16; ++i) {
        buffers.emplace_back(context(), 1000 + 7 * i, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                             MemoryUsage::DeviceLocal);
    }
    Image image(context(), {VK_FORMAT_R32_SFLOAT, {64, 64}, VK_IMAGE_USAGE_STORAGE_BIT});
    const auto during = allocator.stats();
    // 17 resources, at most one new 64 MiB block: no allocation per resource.
    EXPECT_LE(during.blocks, before.blocks + 1);
    EXPECT_EQ(during.allocations, before.allocations + 17);
    const VkDeviceSize granularity = allocator.granularity();
    for (std::size_t i = 0; i < buffers.size(); ++i) {
        const auto& a = buffers[i].allocation();
        EXPECT_EQ(a.offset % granularity, 0u);
        VkMemoryRequirements req{};
        vkGetBufferMemoryRequirements(context().device(), buffers[i].handle(), &req);
        EXPECT_EQ(a.offset % req.alignment, 0u);
        EXPECT_GE(a.size, req.size);
        for (std::size_t j = 0; j < i; ++j) {
            const auto& b = buffers[j].allocation();
            if (a.memory == b.memory) {
                EXPECT_TRUE(a.offset + a.size <= b.offset || b.offset + b.size <= a.offset)
                    << "ranges " << i << " and " << j << " overlap";
            }
        }
    }
    // Freeing everything and allocating again reuses the same memory.
    const VkDeviceSize first_offset = buffers.front().allocation().offset;
    const VkDeviceMemory first_memory = buffers.front().allocation().memory;
    buffers.clear();
    EXPECT_EQ(allocator.stats().allocations, before.allocations + 1);
    Buffer again(context(), 1000, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal);
    EXPECT_EQ(again.allocation().memory, first_memory);
    EXPECT_EQ(again.allocation().offset, first_offset);
    EXPECT_EQ(allocator.stats().blocks, during.blocks);
}

TEST_F(VulkanContext, AllocatorGivesOversizedRequestsTheirOwnBlock) {
    auto& allocator = context().allocator();
    const auto before = allocator.stats();
    Buffer big(context(), allocator.block_size() + 4096, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
               MemoryUsage::DeviceLocal);
    const auto after = allocator.stats();
    EXPECT_EQ(after.blocks, before.blocks + 1);
    EXPECT_GE(after.block_bytes - before.block_bytes, allocator.block_size() + 4096);
}

TEST_F(VulkanContext, BufferUploadReadbackRoundTrip) {
    std::vector<std::uint32_t> data(10000);
    std::iota(data.begin(), data.end(), 12345u);
    Buffer buffer = ramus::engine::create_device_buffer(context(), as_bytes_of(data),
                                                        VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    const auto back = ramus::engine::read_buffer(context(), buffer);
    ASSERT_EQ(back.size(), data.size() * 4);
    EXPECT_EQ(std::memcmp(back.data(), data.data(), back.size()), 0);
    // A partial read at an offset.
    const auto part = ramus::engine::read_buffer(context(), buffer, 400, 8);
    ASSERT_EQ(part.size(), 8u);
    std::uint32_t words[2];
    std::memcpy(words, part.data(), 8);
    EXPECT_EQ(words[0], 12345u + 100);
    EXPECT_EQ(words[1], 12345u + 101);
    EXPECT_THROW(ramus::engine::read_buffer(context(), buffer, 40000, 8), ramus::engine::Error);
}

TEST_F(VulkanContext, ImageUploadReadbackRoundTrip) {
    const VkExtent2D extent{37, 19};
    std::vector<std::uint32_t> texels(extent.width * extent.height);
    for (std::uint32_t y = 0; y < extent.height; ++y) {
        for (std::uint32_t x = 0; x < extent.width; ++x) {
            texels[y * extent.width + x] = (y << 16) | x;
        }
    }
    Image image(context(), {VK_FORMAT_R32_UINT, extent,
                            VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                VK_IMAGE_USAGE_SAMPLED_BIT});
    ramus::engine::upload_image(context(), image, as_bytes_of(texels),
                                VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    const auto back =
        ramus::engine::read_image(context(), image, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    ASSERT_EQ(back.size(), texels.size() * 4);
    EXPECT_EQ(std::memcmp(back.data(), texels.data(), back.size()), 0);
}

TEST_F(VulkanContext, ClearedImageReadsBackTheClearColour) {
    Image image(context(), {VK_FORMAT_R8G8B8A8_UNORM,
                            {8, 4},
                            VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    context().submit_once([&](VkCommandBuffer cmd) {
        ramus::engine::cmd_transition(
            cmd, {image.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                  VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                  VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT});
        const VkClearColorValue colour{{1.0f, 0.5f, 0.0f, 1.0f}};
        const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        vkCmdClearColorImage(cmd, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &colour, 1,
                             &range);
        ramus::engine::cmd_transition(
            cmd, {image.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                  VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                  VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_TRANSFER_READ_BIT});
    });
    const auto back =
        ramus::engine::read_image(context(), image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    ASSERT_EQ(back.size(), 8u * 4 * 4);
    for (std::size_t i = 0; i < back.size(); i += 4) {
        EXPECT_EQ(static_cast<int>(back[i]), 255);
        EXPECT_NEAR(static_cast<int>(back[i + 1]), 128, 1);
        EXPECT_EQ(static_cast<int>(back[i + 2]), 0);
        EXPECT_EQ(static_cast<int>(back[i + 3]), 255);
    }
}

TEST_F(VulkanContext, TimestampsMeasureWork) {
    ramus::engine::TimestampQueries timer(context(), 4);
    Buffer buffer(context(), 64 << 20, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::DeviceLocal);
    context().submit_once([&](VkCommandBuffer cmd) {
        const auto empty = timer.begin(cmd, "empty");
        timer.end(cmd, empty);
        const auto fill = timer.begin(cmd, "fill");
        for (std::uint32_t i = 0; i < 4; ++i) {
            if (i > 0) {
                ramus::engine::cmd_memory_barrier(
                    cmd, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
            }
            vkCmdFillBuffer(cmd, buffer.handle(), 0, VK_WHOLE_SIZE, 0xdeadbeefu + i);
        }
        timer.end(cmd, fill);
    });
    const auto results = timer.results();
    ASSERT_EQ(results.size(), 2u);
    EXPECT_EQ(results[0].name, "empty");
    EXPECT_EQ(results[1].name, "fill");
    EXPECT_GE(results[0].gpu_ms, 0.0);
    // Filling 256 MiB takes a measurable time on any device; an end timestamp written at
    // TOP_OF_PIPE would read ~0 here.
    EXPECT_GT(results[1].gpu_ms, 0.0);
    EXPECT_LT(results[1].gpu_ms, 60000.0);
    timer.reset();
    EXPECT_TRUE(timer.results().empty());
}

TEST(VulkanValidation, CountsAValidationError) {
    if (!ramus::engine::vulkan_device_available()) {
        GTEST_SKIP() << "no Vulkan ICD present";
    }
    auto log = std::make_shared<ramus::engine::ValidationLog>();
    {
        ramus::engine::Context context(
            ramus::engine::ContextConfig{}.validation(true).validation_log(log));
        // A buffer with no usage flags is invalid usage (VUID-VkBufferCreateInfo-usage-...).
        VkBufferCreateInfo info{};
        info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
        info.size = 16;
        info.usage = 0;
        VkBuffer buffer = VK_NULL_HANDLE;
        if (vkCreateBuffer(context.device(), &info, nullptr, &buffer) == VK_SUCCESS) {
            vkDestroyBuffer(context.device(), buffer, nullptr);
        }
    }
    EXPECT_GE(log->count.load(), 1u);
}
