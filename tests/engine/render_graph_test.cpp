// Render graph on the CPU against a fake backend (no GPU; Filament tests its frame graph against a
// NoopDriver the same way): ordering, culling, versions, the planned synchronization2 barriers,
// ping-pong, transient reuse, resize, errors, graphviz and a text snapshot of a V frame.
#include <bit>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/graph/render_graph.h"

namespace ramus::engine {
namespace {

// Hands out distinct non-null dummy handles and records what the graph asks for.
class FakeBackend : public GraphBackend {
public:
    PhysicalImage create_image(const PhysicalImageDesc& desc) override {
        PhysicalImage out;
        out.image = reinterpret_cast<VkImage>(static_cast<std::uintptr_t>(next_++ * 16));
        out.view = reinterpret_cast<VkImageView>(static_cast<std::uintptr_t>(next_++ * 16));
        out.memory_bytes = VkDeviceSize{desc.extent.width} * desc.extent.height *
                           bytes_per_texel(desc.format) * desc.array_layers;
        created_images.push_back(desc);
        live_images.emplace(out.image, desc);
        return out;
    }
    void destroy_image(const PhysicalImage& image) override {
        ASSERT_EQ(live_images.count(image.image), 1u) << "destroyed an image it does not hold";
        destroyed_images.push_back(live_images.at(image.image));
        live_images.erase(image.image);
    }
    PhysicalBuffer create_buffer(const PhysicalBufferDesc& desc) override {
        PhysicalBuffer out;
        out.buffer = reinterpret_cast<VkBuffer>(static_cast<std::uintptr_t>(next_++ * 16));
        out.memory_bytes = desc.size;
        created_buffers.push_back(desc);
        live_buffers.emplace(out.buffer, desc);
        return out;
    }
    void destroy_buffer(const PhysicalBuffer& buffer) override {
        ASSERT_EQ(live_buffers.count(buffer.buffer), 1u) << "destroyed a buffer it does not hold";
        destroyed_buffers.push_back(live_buffers.at(buffer.buffer));
        live_buffers.erase(buffer.buffer);
    }
    void cmd_pipeline_barrier(VkCommandBuffer cmd, const VkDependencyInfo& dep) override {
        Recorded r;
        r.memory.assign(dep.pMemoryBarriers, dep.pMemoryBarriers + dep.memoryBarrierCount);
        r.images.assign(dep.pImageMemoryBarriers,
                        dep.pImageMemoryBarriers + dep.imageMemoryBarrierCount);
        r.buffers.assign(dep.pBufferMemoryBarriers,
                         dep.pBufferMemoryBarriers + dep.bufferMemoryBarrierCount);
        log.push_back("barrier x" +
                      std::to_string(dep.memoryBarrierCount + dep.imageMemoryBarrierCount +
                                     dep.bufferMemoryBarrierCount));
        recorded.push_back(std::move(r));
    }

    static VkDeviceSize bytes_per_texel(VkFormat format) {
        switch (format) {
        case VK_FORMAT_R8_UNORM:
            return 1;
        case VK_FORMAT_R32G32_UINT:
        case VK_FORMAT_R32G32_SFLOAT:
        case VK_FORMAT_R16G16B16A16_SFLOAT:
            return 8;
        default:
            return 4;
        }
    }

    struct Recorded {
        std::vector<VkMemoryBarrier2> memory;
        std::vector<VkImageMemoryBarrier2> images;
        std::vector<VkBufferMemoryBarrier2> buffers;
    };
    std::vector<PhysicalImageDesc> created_images, destroyed_images;
    std::vector<PhysicalBufferDesc> created_buffers, destroyed_buffers;
    std::map<VkImage, PhysicalImageDesc> live_images;
    std::map<VkBuffer, PhysicalBufferDesc> live_buffers;
    std::vector<Recorded> recorded;
    std::vector<std::string> log; ///< barriers and pass callbacks in recording order

private:
    std::uintptr_t next_ = 1;
};

// FakeBackend with memory aliasing: requirements are the texel bytes rounded up to 4 KiB; every
// aliased image records the memory it was placed in.
class AliasingFakeBackend : public FakeBackend {
public:
    bool supports_aliasing() const override { return true; }
    VkMemoryRequirements image_memory_requirements(const PhysicalImageDesc& desc) override {
        const VkDeviceSize bytes = VkDeviceSize{desc.extent.width} * desc.extent.height *
                                   bytes_per_texel(desc.format) * desc.array_layers;
        return {(bytes + 4095) / 4096 * 4096, 4096, 0x1};
    }
    GraphMemory allocate_memory(const VkMemoryRequirements& req) override {
        GraphMemory m;
        m.size = req.size;
        m.backend_id = ++next_memory_;
        allocated.push_back(req.size);
        live_memory.insert(m.backend_id);
        return m;
    }
    void free_memory(const GraphMemory& memory) override {
        ASSERT_EQ(live_memory.count(memory.backend_id), 1u);
        for (const auto& [image, mem] : memory_of) {
            EXPECT_NE(mem, memory.backend_id) << "memory freed while an image lives in it";
        }
        live_memory.erase(memory.backend_id);
        ++freed;
    }
    PhysicalImage create_aliased_image(const PhysicalImageDesc& desc, const GraphMemory& memory,
                                       VkDeviceSize offset) override {
        EXPECT_EQ(live_memory.count(memory.backend_id), 1u);
        EXPECT_LE(image_memory_requirements(desc).size + offset, memory.size);
        PhysicalImage out = create_image(desc);
        out.memory_bytes = 0;
        memory_of[out.image] = memory.backend_id;
        return out;
    }
    void destroy_image(const PhysicalImage& image) override {
        memory_of.erase(image.image);
        FakeBackend::destroy_image(image);
    }

    std::vector<VkDeviceSize> allocated;
    std::set<std::uint64_t> live_memory;
    std::map<VkImage, std::uint64_t> memory_of;
    int freed = 0;

private:
    std::uint64_t next_memory_ = 0;
};

constexpr VkExtent2D kFullHd{1920, 1080};

// A dummy command buffer: the fake backend records barriers, callbacks only log.
VkCommandBuffer fake_cmd() {
    return reinterpret_cast<VkCommandBuffer>(static_cast<std::uintptr_t>(0xC0));
}

ImportedImage imported_output(VkExtent2D extent = kFullHd) {
    ImportedImage out;
    out.image = reinterpret_cast<VkImage>(static_cast<std::uintptr_t>(0x10000));
    out.view = reinterpret_cast<VkImageView>(static_cast<std::uintptr_t>(0x10010));
    out.format = VK_FORMAT_R8G8B8A8_UNORM;
    out.extent = extent;
    out.initial = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE};
    out.final = {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                 VK_ACCESS_2_TRANSFER_READ_BIT};
    return out;
}

ImportedBuffer imported_buffer(std::uintptr_t handle, VkDeviceSize size = 1024) {
    ImportedBuffer out;
    out.buffer = reinterpret_cast<VkBuffer>(handle);
    out.size = size;
    return out;
}

const PlannedPass& planned(const RenderGraph& graph, const std::string& name) {
    for (const PlannedPass& p : graph.plan()) {
        if (p.name == name) {
            return p;
        }
    }
    throw std::runtime_error("pass not in plan: " + name);
}

const VkImageMemoryBarrier2* image_barrier(const PlannedPass& p, const std::string& resource) {
    for (std::size_t i = 0; i < p.barriers.images.size(); ++i) {
        if (p.barriers.image_resources[i] == resource) {
            return &p.barriers.images[i];
        }
    }
    return nullptr;
}

const VkBufferMemoryBarrier2* buffer_barrier(const PlannedPass& p, const std::string& resource) {
    for (std::size_t i = 0; i < p.barriers.buffers.size(); ++i) {
        if (p.barriers.buffer_resources[i] == resource) {
            return &p.barriers.buffers[i];
        }
    }
    return nullptr;
}

const VkMemoryBarrier2* execution_barrier(const PlannedPass& p, const std::string& resource) {
    for (std::size_t i = 0; i < p.barriers.memory.size(); ++i) {
        if (p.barriers.memory_resources[i] == resource) {
            return &p.barriers.memory[i];
        }
    }
    return nullptr;
}

std::size_t barriers_for(const PlannedPass& p, const std::string& resource) {
    return (image_barrier(p, resource) ? 1u : 0u) + (buffer_barrier(p, resource) ? 1u : 0u) +
           (execution_barrier(p, resource) ? 1u : 0u);
}

std::vector<std::string> order_of(const RenderGraph& graph) {
    std::vector<std::string> names;
    for (const PlannedPass& p : graph.plan()) {
        names.push_back(p.name);
    }
    return names;
}

std::string graph_error(const std::function<void()>& f) {
    try {
        f();
    } catch (const GraphError& e) {
        return e.what();
    }
    return "(no GraphError)";
}

// --- barriers ----------------------------------------------------------------------------------

TEST(RenderGraphBarriers, ComputeStorageWriteThenFragmentSampledRead) {
    FakeBackend backend;
    RenderGraph graph(backend);
    ImageHandle field =
        graph.create_image("field", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
    ImageHandle out = graph.import_image("out", imported_output());
    graph.add_pass("solve", PassKind::Compute,
                   [&](PassBuilder& b) { field = b.write(field, Access::StorageWrite); }, {});
    graph.add_pass("shade", PassKind::Graphics,
                   [&](PassBuilder& b) {
                       b.read(field, Access::Sampled);
                       out = b.write(out, Access::ColorAttachment);
                   },
                   {});
    graph.compile(kFullHd);

    const VkImageMemoryBarrier2* b = image_barrier(planned(graph, "shade"), "field");
    ASSERT_NE(b, nullptr);
    EXPECT_EQ(b->sType, VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2);
    EXPECT_EQ(b->srcStageMask, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    EXPECT_EQ(b->srcAccessMask, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    EXPECT_EQ(b->dstStageMask, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT);
    EXPECT_EQ(b->dstAccessMask, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    EXPECT_EQ(b->oldLayout, VK_IMAGE_LAYOUT_GENERAL);
    EXPECT_EQ(b->newLayout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    EXPECT_EQ(b->image, graph.physical_image(field).image);
    EXPECT_EQ(b->srcQueueFamilyIndex, VK_QUEUE_FAMILY_IGNORED);
    EXPECT_EQ(b->subresourceRange.aspectMask, VK_IMAGE_ASPECT_COLOR_BIT);
    EXPECT_EQ(b->subresourceRange.levelCount, 1u);
    EXPECT_EQ(b->subresourceRange.layerCount, 1u);

    // The output's first use discards its content (UNDEFINED) and waits for nothing.
    const VkImageMemoryBarrier2* o = image_barrier(planned(graph, "shade"), "out");
    ASSERT_NE(o, nullptr);
    EXPECT_EQ(o->oldLayout, VK_IMAGE_LAYOUT_UNDEFINED);
    EXPECT_EQ(o->newLayout, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    EXPECT_EQ(o->srcStageMask, VK_PIPELINE_STAGE_2_NONE);
    EXPECT_EQ(o->dstStageMask, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT);
    EXPECT_EQ(o->dstAccessMask,
              VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);

    // The field's first use in a frame discards it and waits for last frame's uses of it.
    const VkImageMemoryBarrier2* f = image_barrier(planned(graph, "solve"), "field");
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(f->oldLayout, VK_IMAGE_LAYOUT_UNDEFINED);
    EXPECT_EQ(f->newLayout, VK_IMAGE_LAYOUT_GENERAL);
    EXPECT_EQ(f->srcStageMask & VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
              VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT);
    EXPECT_EQ(f->dstStageMask, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    EXPECT_EQ(f->dstAccessMask, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);

    // Final: the output goes to TRANSFER_SRC_OPTIMAL for the readback copy.
    const BarrierBatch& fin = graph.final_barriers();
    ASSERT_EQ(fin.images.size(), 1u);
    EXPECT_EQ(fin.image_resources[0], "out");
    EXPECT_EQ(fin.images[0].oldLayout, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    EXPECT_EQ(fin.images[0].newLayout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    EXPECT_EQ(fin.images[0].srcStageMask, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT);
    EXPECT_EQ(fin.images[0].srcAccessMask, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    EXPECT_EQ(fin.images[0].dstStageMask, VK_PIPELINE_STAGE_2_TRANSFER_BIT);
    EXPECT_EQ(fin.images[0].dstAccessMask, VK_ACCESS_2_TRANSFER_READ_BIT);
}

TEST(RenderGraphBarriers, NoBarrierBetweenTwoSampledReadsInOneLayout) {
    FakeBackend backend;
    RenderGraph graph(backend);
    ImageHandle depth =
        graph.create_image("depth", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
    ImageHandle a = graph.create_image("a", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
    ImageHandle c = graph.create_image("c", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
    ImageHandle out = graph.import_image("out", imported_output());
    graph.add_pass("write depth", PassKind::Compute,
                   [&](PassBuilder& b) { depth = b.write(depth, Access::StorageWrite); }, {});
    graph.add_pass("read 1", PassKind::Compute,
                   [&](PassBuilder& b) {
                       b.read(depth, Access::Sampled);
                       a = b.write(a, Access::StorageWrite);
                   },
                   {});
    graph.add_pass("read 2", PassKind::Compute,
                   [&](PassBuilder& b) {
                       b.read(depth, Access::Sampled);
                       c = b.write(c, Access::StorageWrite);
                   },
                   {});
    graph.add_pass("combine", PassKind::Compute,
                   [&](PassBuilder& b) {
                       b.read(a, Access::Sampled);
                       b.read(c, Access::Sampled);
                       out = b.write(out, Access::StorageWrite);
                   },
                   {});
    graph.compile(kFullHd);
    EXPECT_EQ(barriers_for(planned(graph, "read 1"), "depth"), 1u);
    EXPECT_EQ(barriers_for(planned(graph, "read 2"), "depth"), 0u);
    // read 2's only barrier is the first-use transition of its own output.
    ASSERT_EQ(planned(graph, "read 2").barriers.size(), 1u);
    EXPECT_NE(image_barrier(planned(graph, "read 2"), "c"), nullptr);
}

TEST(RenderGraphBarriers, ReadsOfOneVersionInTwoStagesShareOneBarrier) {
    FakeBackend backend;
    RenderGraph graph(backend);
    ImageHandle depth =
        graph.create_image("depth", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
    ImageHandle out = graph.import_image("out", imported_output());
    ImageHandle tmp = graph.create_image("tmp", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
    graph.add_pass("write", PassKind::Compute,
                   [&](PassBuilder& b) { depth = b.write(depth, Access::StorageWrite); }, {});
    graph.add_pass("compute read", PassKind::Compute,
                   [&](PassBuilder& b) {
                       b.read(depth, Access::Sampled);
                       tmp = b.write(tmp, Access::StorageWrite);
                   },
                   {});
    graph.add_pass("fragment read", PassKind::Graphics,
                   [&](PassBuilder& b) {
                       b.read(depth, Access::Sampled);
                       b.read(tmp, Access::Sampled);
                       out = b.write(out, Access::ColorAttachment);
                   },
                   {});
    graph.compile(kFullHd);
    // The first read's barrier makes the write visible to both readers' stages; the fragment
    // read in the later pass needs nothing more.
    const VkImageMemoryBarrier2* b = image_barrier(planned(graph, "compute read"), "depth");
    ASSERT_NE(b, nullptr);
    EXPECT_EQ(b->oldLayout, VK_IMAGE_LAYOUT_GENERAL);
    EXPECT_EQ(b->newLayout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    EXPECT_EQ(b->srcStageMask, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    EXPECT_EQ(b->srcAccessMask, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    EXPECT_EQ(b->dstStageMask,
              VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT);
    EXPECT_EQ(b->dstAccessMask, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    EXPECT_EQ(barriers_for(planned(graph, "fragment read"), "depth"), 0u);
}

TEST(RenderGraphBarriers, ReadAfterWriteOnBuffersForIndirectDraw) {
    FakeBackend backend;
    RenderGraph graph(backend);
    BufferHandle verts = graph.create_buffer("contour vertices", {1 << 20, 0, 0});
    BufferHandle args = graph.create_buffer("contour args", {16, 0, 0});
    ImageHandle out = graph.import_image("out", imported_output());
    graph.add_pass("emit", PassKind::Compute,
                   [&](PassBuilder& b) {
                       verts = b.write(verts, Access::StorageWrite);
                       args = b.write(args, Access::StorageWrite);
                   },
                   {});
    graph.add_pass("draw", PassKind::Graphics,
                   [&](PassBuilder& b) {
                       b.read(verts, Access::Vertex);
                       b.read(args, Access::Indirect);
                       out = b.write(out, Access::ColorAttachment);
                   },
                   {});
    graph.compile(kFullHd);
    const PlannedPass& draw = planned(graph, "draw");
    const VkBufferMemoryBarrier2* v = buffer_barrier(draw, "contour vertices");
    ASSERT_NE(v, nullptr);
    EXPECT_EQ(v->srcStageMask, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    EXPECT_EQ(v->srcAccessMask, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    EXPECT_EQ(v->dstStageMask, VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT);
    EXPECT_EQ(v->dstAccessMask, VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT);
    EXPECT_EQ(v->buffer, graph.physical_buffer(verts).buffer);
    EXPECT_EQ(v->size, VK_WHOLE_SIZE);
    const VkBufferMemoryBarrier2* a = buffer_barrier(draw, "contour args");
    ASSERT_NE(a, nullptr);
    EXPECT_EQ(a->dstStageMask, VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT);
    EXPECT_EQ(a->dstAccessMask, VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT);
    // Usage derived from the declared accesses.
    EXPECT_EQ(backend.created_buffers.size(), 2u);
    for (const PhysicalBufferDesc& d : backend.created_buffers) {
        if (d.size == 16) {
            EXPECT_EQ(d.usage,
                      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
        } else {
            EXPECT_EQ(d.usage,
                      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
        }
    }
}

TEST(RenderGraphBarriers, WriteAfterReadIsAnExecutionDependency) {
    FakeBackend backend;
    RenderGraph graph(backend);
    BufferHandle params = graph.import_buffer("params", imported_buffer(0x500));
    ImageHandle out = graph.import_image("out", imported_output());
    graph.add_pass("use", PassKind::Compute,
                   [&](PassBuilder& b) {
                       b.read(params, Access::StorageRead);
                       out = b.write(out, Access::StorageWrite);
                   },
                   {});
    graph.add_pass("update", PassKind::Compute,
                   [&](PassBuilder& b) { params = b.write(params, Access::StorageWrite); }, {});
    graph.compile(kFullHd);
    const PlannedPass& update = planned(graph, "update");
    EXPECT_EQ(buffer_barrier(update, "params"), nullptr);
    const VkMemoryBarrier2* m = execution_barrier(update, "params");
    ASSERT_NE(m, nullptr);
    EXPECT_EQ(m->sType, VK_STRUCTURE_TYPE_MEMORY_BARRIER_2);
    EXPECT_EQ(m->srcStageMask, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    EXPECT_EQ(m->srcAccessMask, VK_ACCESS_2_NONE);
    EXPECT_EQ(m->dstStageMask, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    EXPECT_EQ(m->dstAccessMask, VK_ACCESS_2_NONE);
    // The read of the imported (never written this frame) buffer needs no barrier.
    EXPECT_EQ(barriers_for(planned(graph, "use"), "params"), 0u);
}

TEST(RenderGraphBarriers, WriteAfterWriteIsAMemoryDependency) {
    FakeBackend backend;
    RenderGraph graph(backend);
    BufferHandle counts = graph.import_buffer("counts", imported_buffer(0x600));
    ImageHandle img = graph.import_image("img", imported_output());
    graph.add_pass("clear", PassKind::Transfer,
                   [&](PassBuilder& b) {
                       counts = b.write(counts, Access::TransferDst);
                       img = b.write(img, Access::TransferDst);
                   },
                   {});
    graph.add_pass("accumulate", PassKind::Compute,
                   [&](PassBuilder& b) {
                       counts = b.write(counts, Access::StorageReadWrite);
                       img = b.write(img, Access::StorageWrite);
                   },
                   {});
    graph.compile(kFullHd);
    const PlannedPass& acc = planned(graph, "accumulate");
    const VkBufferMemoryBarrier2* c = buffer_barrier(acc, "counts");
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->srcStageMask, VK_PIPELINE_STAGE_2_TRANSFER_BIT);
    EXPECT_EQ(c->srcAccessMask, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    EXPECT_EQ(c->dstStageMask, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    EXPECT_EQ(c->dstAccessMask,
              VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    const VkImageMemoryBarrier2* i = image_barrier(acc, "img");
    ASSERT_NE(i, nullptr);
    EXPECT_EQ(i->oldLayout, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    EXPECT_EQ(i->newLayout, VK_IMAGE_LAYOUT_GENERAL);
    EXPECT_EQ(i->srcStageMask, VK_PIPELINE_STAGE_2_TRANSFER_BIT);
    EXPECT_EQ(i->srcAccessMask, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    EXPECT_EQ(i->dstAccessMask, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    // Final: img from GENERAL to TRANSFER_SRC; counts has no final requirement.
    ASSERT_EQ(graph.final_barriers().images.size(), 1u);
    EXPECT_EQ(graph.final_barriers().images[0].oldLayout, VK_IMAGE_LAYOUT_GENERAL);
    EXPECT_TRUE(graph.final_barriers().buffers.empty());
}

TEST(RenderGraphBarriers, ImportedReadbackBufferIsMadeVisibleToTheHost) {
    FakeBackend backend;
    RenderGraph graph(backend);
    ImportedBuffer rb = imported_buffer(0x700, 1920 * 1080 * 4);
    rb.final = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
    BufferHandle readback = graph.import_buffer("readback", rb);
    ImageHandle img = graph.create_image("img", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
    graph.add_pass("fill", PassKind::Compute,
                   [&](PassBuilder& b) { img = b.write(img, Access::StorageWrite); }, {});
    graph.add_pass("copy", PassKind::Transfer,
                   [&](PassBuilder& b) {
                       b.read(img, Access::TransferSrc);
                       readback = b.write(readback, Access::TransferDst);
                   },
                   {});
    graph.compile(kFullHd);
    const VkImageMemoryBarrier2* i = image_barrier(planned(graph, "copy"), "img");
    ASSERT_NE(i, nullptr);
    EXPECT_EQ(i->newLayout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    EXPECT_EQ(i->dstStageMask, VK_PIPELINE_STAGE_2_TRANSFER_BIT);
    EXPECT_EQ(i->dstAccessMask, VK_ACCESS_2_TRANSFER_READ_BIT);
    const BarrierBatch& fin = graph.final_barriers();
    ASSERT_EQ(fin.buffers.size(), 1u);
    EXPECT_EQ(fin.buffers[0].buffer, rb.buffer);
    EXPECT_EQ(fin.buffers[0].srcStageMask, VK_PIPELINE_STAGE_2_TRANSFER_BIT);
    EXPECT_EQ(fin.buffers[0].srcAccessMask, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    EXPECT_EQ(fin.buffers[0].dstStageMask, VK_PIPELINE_STAGE_2_HOST_BIT);
    EXPECT_EQ(fin.buffers[0].dstAccessMask, VK_ACCESS_2_HOST_READ_BIT);
}

TEST(RenderGraphBarriers, DepthAttachmentLayoutsAndReadOnlyUse) {
    FakeBackend backend;
    RenderGraph graph(backend);
    ImageHandle z = graph.create_image("z", ImageDesc::frame_relative(VK_FORMAT_D32_SFLOAT));
    ImageHandle out = graph.import_image("out", imported_output());
    graph.add_pass("prepass", PassKind::Graphics,
                   [&](PassBuilder& b) { z = b.write(z, Access::DepthAttachment); }, {});
    graph.add_pass("shade", PassKind::Graphics,
                   [&](PassBuilder& b) {
                       b.read(z, Access::DepthAttachmentReadOnly);
                       out = b.write(out, Access::ColorAttachment);
                   },
                   {});
    graph.compile(kFullHd);
    const VkImageMemoryBarrier2* first = image_barrier(planned(graph, "prepass"), "z");
    ASSERT_NE(first, nullptr);
    EXPECT_EQ(first->newLayout, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
    EXPECT_EQ(first->subresourceRange.aspectMask, VK_IMAGE_ASPECT_DEPTH_BIT);
    const VkImageMemoryBarrier2* b = image_barrier(planned(graph, "shade"), "z");
    ASSERT_NE(b, nullptr);
    EXPECT_EQ(b->oldLayout, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
    EXPECT_EQ(b->newLayout, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);
    const VkPipelineStageFlags2 tests =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    EXPECT_EQ(b->srcStageMask, tests);
    EXPECT_EQ(b->srcAccessMask, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
    EXPECT_EQ(b->dstStageMask, tests);
    EXPECT_EQ(b->dstAccessMask, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT);
    EXPECT_EQ(graph.image_usage(z), VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT);
}

// --- ordering and culling ------------------------------------------------------------------------

TEST(RenderGraphOrder, FollowsDataFlowWhenDeclaredOutOfOrder) {
    FakeBackend backend;
    RenderGraph graph(backend);
    ImageHandle v = graph.create_image("v", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
    ImageHandle seeds = graph.create_image("seeds", ImageDesc::frame_relative(VK_FORMAT_R32_UINT));
    ImageHandle out = graph.import_image("out", imported_output());
    // Handles are values: a consumer may name the version a later-declared pass produces.
    const ImageHandle v1{v.index, 1};
    const ImageHandle seeds1{seeds.index, 1};
    graph.add_pass("composite", PassKind::Compute,
                   [&](PassBuilder& b) {
                       b.read(v1, Access::Sampled);
                       out = b.write(out, Access::StorageWrite);
                   },
                   {});
    graph.add_pass("resolve", PassKind::Compute,
                   [&](PassBuilder& b) {
                       b.read(seeds1, Access::StorageRead);
                       EXPECT_EQ(b.write(v, Access::StorageWrite), v1);
                   },
                   {});
    graph.add_pass("seed", PassKind::Compute,
                   [&](PassBuilder& b) { EXPECT_EQ(b.write(seeds, Access::StorageWrite), seeds1); },
                   {});
    graph.compile(kFullHd);
    EXPECT_EQ(order_of(graph), (std::vector<std::string>{"seed", "resolve", "composite"}));
}

TEST(RenderGraphOrder, WriteAfterReadOrdersTheReaderFirst) {
    FakeBackend backend;
    RenderGraph graph(backend);
    BufferHandle params = graph.import_buffer("params", imported_buffer(0x500));
    const BufferHandle params0 = params;
    ImageHandle out = graph.import_image("out", imported_output());
    graph.add_pass("update", PassKind::Transfer,
                   [&](PassBuilder& b) { params = b.write(params, Access::TransferDst); }, {});
    graph.add_pass("use old", PassKind::Compute,
                   [&](PassBuilder& b) {
                       b.read(params0, Access::Uniform);
                       out = b.write(out, Access::StorageWrite);
                   },
                   {});
    graph.compile(kFullHd);
    EXPECT_EQ(order_of(graph), (std::vector<std::string>{"use old", "update"}));
}

TEST(RenderGraphOrder, IndependentPassesKeepDeclarationOrder) {
    FakeBackend backend;
    RenderGraph graph(backend);
    ImageHandle out = graph.import_image("out", imported_output());
    std::vector<ImageHandle> parts;
    for (const char* name : {"c", "a", "d", "b"}) {
        ImageHandle h = graph.create_image(name, ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
        graph.add_pass(std::string("make ") + name, PassKind::Compute,
                       [&](PassBuilder& b) { h = b.write(h, Access::StorageWrite); }, {});
        parts.push_back(h);
    }
    graph.add_pass("gather", PassKind::Compute,
                   [&](PassBuilder& b) {
                       for (ImageHandle h : parts) {
                           b.read(h, Access::Sampled);
                       }
                       out = b.write(out, Access::StorageWrite);
                   },
                   {});
    graph.compile(kFullHd);
    EXPECT_EQ(order_of(graph),
              (std::vector<std::string>{"make c", "make a", "make d", "make b", "gather"}));
}

TEST(RenderGraphCulling, PassesWhoseOutputsNobodyReadsAreCulled) {
    FakeBackend backend;
    RenderGraph graph(backend);
    ImageHandle out = graph.import_image("out", imported_output());
    ImageHandle used = graph.create_image("used", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
    ImageHandle debug =
        graph.create_image("debug", ImageDesc::frame_relative(VK_FORMAT_R8G8B8A8_UNORM));
    ImageHandle feeds_debug =
        graph.create_image("feeds debug", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
    int executed_debug = 0;
    int executed_main = 0;
    int executed_stats = 0;
    const PassId p_feed = graph.add_pass(
        "feed debug", PassKind::Compute,
        [&](PassBuilder& b) { feeds_debug = b.write(feeds_debug, Access::StorageWrite); },
        [&](PassContext&) { ++executed_debug; });
    const PassId p_debug = graph.add_pass(
        "debug view", PassKind::Compute,
        [&](PassBuilder& b) {
            b.read(feeds_debug, Access::Sampled);
            debug = b.write(debug, Access::StorageWrite);
        },
        [&](PassContext&) { ++executed_debug; });
    const PassId p_used = graph.add_pass(
        "make used", PassKind::Compute,
        [&](PassBuilder& b) { used = b.write(used, Access::StorageWrite); },
        [&](PassContext&) { ++executed_main; });
    const PassId p_out = graph.add_pass(
        "composite", PassKind::Compute,
        [&](PassBuilder& b) {
            b.read(used, Access::Sampled);
            out = b.write(out, Access::StorageWrite);
        },
        [&](PassContext&) { ++executed_main; });
    const PassId p_stats = graph.add_pass(
        "stats", PassKind::Compute, [&](PassBuilder& b) { b.side_effect(); },
        [&](PassContext&) { ++executed_stats; });
    graph.compile(kFullHd);
    EXPECT_TRUE(graph.is_culled(p_feed));
    EXPECT_TRUE(graph.is_culled(p_debug));
    EXPECT_FALSE(graph.is_culled(p_used));
    EXPECT_FALSE(graph.is_culled(p_out));
    EXPECT_FALSE(graph.is_culled(p_stats));
    EXPECT_EQ(order_of(graph), (std::vector<std::string>{"make used", "composite", "stats"}));
    // Culled passes' resources get no physical image.
    EXPECT_EQ(backend.created_images.size(), 1u);
    EXPECT_THROW(graph.physical_image(debug), GraphError);
    graph.execute(fake_cmd());
    EXPECT_EQ(executed_debug, 0);
    EXPECT_EQ(executed_main, 2);
    EXPECT_EQ(executed_stats, 1);
}

// --- ping-pong (JFA) -------------------------------------------------------------------------

TEST(RenderGraphPingPong, JfaStepsAlternateWithABarrierBetweenEverySteps) {
    FakeBackend backend;
    RenderGraph graph(backend);
    const std::uint32_t n = std::max(kFullHd.width, kFullHd.height);
    const auto steps = static_cast<std::uint32_t>(std::bit_width(n - 1)); // ceil(log2 n)
    ASSERT_EQ(steps, 11u);
    PingPong jfa = graph.create_ping_pong("jfa", ImageDesc::frame_relative(VK_FORMAT_R32_UINT));
    ImageHandle out = graph.import_image("out", imported_output());
    std::vector<std::string> executed;
    graph.add_pass(
        "jfa init", PassKind::Compute,
        [&](PassBuilder& b) { jfa.advance(b.write(jfa.target(), Access::StorageWrite)); },
        [&](PassContext&) { executed.push_back("init"); });
    std::vector<std::pair<ImageHandle, ImageHandle>> step_io; // (read, written)
    for (std::uint32_t i = 0; i < steps; ++i) {
        graph.add_pass(
            "jfa step " + std::to_string(i), PassKind::Compute,
            [&](PassBuilder& b) {
                const ImageHandle src = b.read(jfa.current(), Access::StorageRead);
                const ImageHandle dst = b.write(jfa.target(), Access::StorageWrite);
                step_io.emplace_back(src, dst);
                jfa.advance(dst);
            },
            [&executed, i, step = (1u << (steps - 1 - i))](PassContext& ctx) {
                executed.push_back("step " + std::to_string(step));
            });
    }
    graph.add_pass("v resolve", PassKind::Compute,
                   [&](PassBuilder& b) {
                       b.read(jfa.current(), Access::StorageRead);
                       out = b.write(out, Access::StorageWrite);
                   },
                   {});
    // init + 11 steps = 12 writes: the last one went to image 1.
    EXPECT_EQ(jfa.writes, steps + 1);
    EXPECT_EQ(jfa.latest_index(), 1u);
    EXPECT_EQ(jfa.current().index, jfa.images[1].index);
    graph.compile(kFullHd);

    const VkImage img[2] = {graph.physical_image(jfa.images[0]).image,
                            graph.physical_image(jfa.images[1]).image};
    ASSERT_NE(img[0], img[1]);
    EXPECT_EQ(graph.physical_image(jfa.current()).image, img[1]);
    EXPECT_EQ(backend.created_images.size(), 2u);

    const std::vector<PlannedPass>& plan = graph.plan();
    ASSERT_EQ(plan.size(), steps + 2);
    for (std::uint32_t i = 0; i < steps; ++i) {
        const PlannedPass& p = plan[i + 1];
        ASSERT_EQ(p.name, "jfa step " + std::to_string(i));
        const std::uint32_t read_index = i % 2; // step 0 reads init's image 0
        EXPECT_EQ(step_io[i].first.index, jfa.images[read_index].index);
        EXPECT_EQ(step_io[i].second.index, jfa.images[1 - read_index].index);
        ASSERT_EQ(p.barriers.images.size(), 2u) << p.name;
        const std::string read_name = "jfa[" + std::to_string(read_index) + "]";
        const std::string write_name = "jfa[" + std::to_string(1 - read_index) + "]";
        const VkImageMemoryBarrier2* r = image_barrier(p, read_name);
        const VkImageMemoryBarrier2* w = image_barrier(p, write_name);
        ASSERT_NE(r, nullptr);
        ASSERT_NE(w, nullptr);
        EXPECT_EQ(r->image, img[read_index]);
        EXPECT_EQ(w->image, img[1 - read_index]);
        // RAW on the image read: the previous pass's storage write made visible.
        EXPECT_EQ(r->oldLayout, VK_IMAGE_LAYOUT_GENERAL);
        EXPECT_EQ(r->newLayout, VK_IMAGE_LAYOUT_GENERAL);
        EXPECT_EQ(r->srcStageMask, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
        EXPECT_EQ(r->srcAccessMask, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
        EXPECT_EQ(r->dstStageMask, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
        EXPECT_EQ(r->dstAccessMask, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
        // The image written: discarded on step 0, afterwards WAR (previous step read it) and
        // WAW (the step before wrote it).
        EXPECT_EQ(w->oldLayout, i == 0 ? VK_IMAGE_LAYOUT_UNDEFINED : VK_IMAGE_LAYOUT_GENERAL);
        EXPECT_EQ(w->newLayout, VK_IMAGE_LAYOUT_GENERAL);
        EXPECT_EQ(w->srcStageMask, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
        EXPECT_EQ(w->srcAccessMask, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
        EXPECT_EQ(w->dstAccessMask, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    }
    graph.execute(fake_cmd());
    ASSERT_EQ(executed.size(), steps + 1);
    EXPECT_EQ(executed[0], "init");
    EXPECT_EQ(executed[1], "step 1024");
    EXPECT_EQ(executed[steps], "step 1");
}

TEST(RenderGraphPingPong, AdvanceRejectsAForeignHandleAndCurrentNeedsAWrite) {
    FakeBackend backend;
    RenderGraph graph(backend);
    PingPong pp = graph.create_ping_pong("pp", ImageDesc::frame_relative(VK_FORMAT_R32_UINT));
    EXPECT_THROW(pp.current(), GraphError);
    EXPECT_THROW(pp.advance(pp.images[1]), GraphError);
    EXPECT_EQ(graph.image_name(pp.images[0]), "pp[0]");
    EXPECT_EQ(graph.image_name(pp.images[1]), "pp[1]");
}

// --- errors -----------------------------------------------------------------------------------

TEST(RenderGraphErrors, CycleNamesPassesAndResources) {
    FakeBackend backend;
    RenderGraph graph(backend);
    ImageHandle x = graph.create_image("x", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
    ImageHandle y = graph.create_image("y", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
    graph.add_pass("a", PassKind::Compute,
                   [&](PassBuilder& b) {
                       b.read(ImageHandle{y.index, 1}, Access::Sampled);
                       (void)b.write(x, Access::StorageWrite);
                   },
                   {});
    graph.add_pass("b", PassKind::Compute,
                   [&](PassBuilder& b) {
                       b.read(ImageHandle{x.index, 1}, Access::Sampled);
                       (void)b.write(y, Access::StorageWrite);
                       b.side_effect();
                   },
                   {});
    EXPECT_EQ(graph_error([&] { graph.compile(kFullHd); }),
              "render graph dependency cycle: 'a' -> 'b' (via 'x') -> 'a' (via 'y')");
}

TEST(RenderGraphErrors, ReadOfANeverWrittenResource) {
    FakeBackend backend;
    RenderGraph graph(backend);
    ImageHandle normals =
        graph.create_image("normals", ImageDesc::frame_relative(VK_FORMAT_R16G16B16A16_SFLOAT));
    ImageHandle out = graph.import_image("out", imported_output());
    graph.add_pass("shade", PassKind::Compute,
                   [&](PassBuilder& b) {
                       b.read(normals, Access::Sampled);
                       out = b.write(out, Access::StorageWrite);
                   },
                   {});
    EXPECT_EQ(graph_error([&] { graph.compile(kFullHd); }),
              "pass 'shade' reads 'normals', which is never written");
}

TEST(RenderGraphErrors, ReadOfAVersionNoPassWrites) {
    FakeBackend backend;
    RenderGraph graph(backend);
    ImageHandle a = graph.create_image("a", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
    graph.add_pass("p", PassKind::Compute,
                   [&](PassBuilder& b) {
                       b.read(ImageHandle{a.index, 2}, Access::Sampled);
                       b.side_effect();
                   },
                   {});
    EXPECT_EQ(graph_error([&] { graph.compile(kFullHd); }),
              "pass 'p' uses version 2 of 'a', which no pass writes");
}

TEST(RenderGraphErrors, TwoWritersOfOneVersion) {
    FakeBackend backend;
    RenderGraph graph(backend);
    ImageHandle out = graph.import_image("out", imported_output());
    graph.add_pass("first", PassKind::Compute,
                   [&](PassBuilder& b) { (void)b.write(out, Access::StorageWrite); }, {});
    graph.add_pass("second", PassKind::Compute,
                   [&](PassBuilder& b) { (void)b.write(out, Access::StorageWrite); }, {});
    EXPECT_EQ(graph_error([&] { graph.compile(kFullHd); }),
              "passes 'first' and 'second' both write version 1 of 'out' (use the handle that "
              "write() returned)");
}

TEST(RenderGraphErrors, DeclarationMistakes) {
    FakeBackend backend;
    RenderGraph graph(backend);
    ImageHandle img = graph.create_image("img", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
    BufferHandle buf = graph.create_buffer("buf", {64, 0, 0});
    EXPECT_EQ(graph_error([&] {
                  graph.add_pass(
                      "p1", PassKind::Compute,
                      [&](PassBuilder& b) { (void)b.write(img, Access::ColorAttachment); }, {});
              }),
              "pass 'p1', resource 'img': colour attachment access on an image is impossible in "
              "a compute pass");
    EXPECT_EQ(graph_error([&] {
                  graph.add_pass("p2", PassKind::Compute,
                                 [&](PassBuilder& b) { b.read(img, Access::StorageWrite); }, {});
              }),
              "pass 'p2', resource 'img': storage write must be declared with write()");
    EXPECT_EQ(graph_error([&] {
                  graph.add_pass("p3", PassKind::Graphics,
                                 [&](PassBuilder& b) { b.read(buf, Access::Sampled); }, {});
              }),
              "pass 'p3', resource 'buf': sampled access on a buffer is impossible in a graphics "
              "pass");
    EXPECT_EQ(graph_error([&] {
                  graph.add_pass("p4", PassKind::Compute,
                                 [&](PassBuilder& b) {
                                     b.read(img, Access::Sampled);
                                     (void)b.write(img, Access::StorageWrite);
                                 },
                                 {});
              }),
              "pass 'p4', resource 'img': declared twice; a read and a write of one resource in "
              "one pass need Access::StorageReadWrite");
    EXPECT_EQ(graph_error([&] {
                  graph.add_pass(
                      "p5", PassKind::Graphics,
                      [&](PassBuilder& b) { (void)b.write(img, Access::DepthAttachment); }, {});
              }),
              "pass 'p5', resource 'img': depth attachment access needs a depth format");
    EXPECT_EQ(graph_error([&] {
                  graph.create_image("img", ImageDesc::frame_relative(VK_FORMAT_R8_UNORM));
              }),
              "render graph resource 'img' declared twice");
    EXPECT_EQ(graph_error([&] {
                  graph.create_image("bad", ImageDesc::frame_relative(VK_FORMAT_UNDEFINED));
              }),
              "image 'bad': format is undefined");
    EXPECT_EQ(
        graph_error([&] {
            graph.create_image("huge", ImageDesc::absolute(VK_FORMAT_R8_UNORM, {100000, 100000}));
        }),
        "image 'huge': extent 100000x100000 is outside 1..16384");
    // Failed declarations leave nothing behind: the graph still compiles (to nothing).
    graph.compile(kFullHd);
    EXPECT_TRUE(graph.plan().empty());
    EXPECT_EQ(graph_error([&] {
                  graph.compile({0, 0});
              }),
              "render graph frame extent 0x0 is outside 1..16384");
    EXPECT_EQ(graph_error([&] {
                  graph.compile({100000, 100000});
              }),
              "render graph frame extent 100000x100000 is outside 1..16384");
    EXPECT_EQ(graph_error([&] { graph.execute(fake_cmd()); }),
              "render graph is not compiled (call compile() after declaring passes)");
}

TEST(RenderGraphErrors, ChangingTheGraphAfterCompileNeedsACompile) {
    FakeBackend backend;
    RenderGraph graph(backend);
    ImageHandle out = graph.import_image("out", imported_output());
    graph.add_pass("a", PassKind::Compute,
                   [&](PassBuilder& b) { out = b.write(out, Access::StorageWrite); }, {});
    graph.compile(kFullHd);
    graph.execute(fake_cmd());
    ImageHandle img = graph.create_image("late", ImageDesc::frame_relative(VK_FORMAT_R8_UNORM));
    EXPECT_EQ(graph_error([&] { graph.execute(fake_cmd()); }),
              "render graph is not compiled (call compile() after declaring passes)");
    EXPECT_EQ(graph_error([&] { graph.set_imported_image(img, VK_NULL_HANDLE, VK_NULL_HANDLE); }),
              "image 'late' is not imported");
    graph.compile(kFullHd);
    graph.set_imported_image(out, VK_NULL_HANDLE, VK_NULL_HANDLE);
    EXPECT_EQ(graph_error([&] { graph.execute(fake_cmd()); }),
              "imported image 'out' has no VkImage");
}

// --- execution ----------------------------------------------------------------------------------

class LogTimer : public PassTimer {
public:
    explicit LogTimer(std::vector<std::string>& log) : log_(log) {}
    void begin_pass(VkCommandBuffer, std::uint32_t order, std::string_view name) override {
        log_.push_back("begin " + std::to_string(order) + " " + std::string(name));
    }
    void end_pass(VkCommandBuffer, std::uint32_t order, std::string_view name) override {
        log_.push_back("end " + std::to_string(order) + " " + std::string(name));
    }

private:
    std::vector<std::string>& log_;
};

TEST(RenderGraphExecute, RecordsBarriersThenCallbacksWithLookups) {
    FakeBackend backend;
    RenderGraph graph(backend);
    ImageHandle field =
        graph.create_image("field", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT, 0.5f));
    ImageHandle other =
        graph.create_image("other", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
    ImageHandle out = graph.import_image("out", imported_output());
    VkImage seen_image = VK_NULL_HANDLE;
    VkImageLayout seen_layout = VK_IMAGE_LAYOUT_MAX_ENUM;
    VkExtent2D seen_extent{};
    VkImageView seen_view = VK_NULL_HANDLE;
    std::string lookup_error;
    graph.add_pass(
        "solve", PassKind::Compute,
        [&](PassBuilder& b) {
            field = b.write(field, Access::StorageWrite);
            other = b.write(other, Access::StorageWrite);
        },
        [&](PassContext& ctx) {
            EXPECT_EQ(ctx.command_buffer(), fake_cmd());
            backend.log.push_back("solve");
        });
    graph.add_pass(
        "shade", PassKind::Graphics,
        [&](PassBuilder& b) {
            b.read(field, Access::Sampled);
            out = b.write(out, Access::ColorAttachment);
        },
        [&, field, out](PassContext& ctx) {
            backend.log.push_back("shade");
            seen_image = ctx.image(field);
            seen_layout = ctx.image_layout(field);
            seen_extent = ctx.image_extent(field);
            seen_view = ctx.image_view(out);
            EXPECT_EQ(ctx.frame_extent().width, 1920u);
            lookup_error = graph_error([&] { ctx.image(other); });
        });
    graph.add_pass("use other", PassKind::Compute,
                   [&](PassBuilder& b) {
                       b.read(other, Access::Sampled);
                       b.side_effect();
                   },
                   {});
    graph.compile(kFullHd);
    std::vector<std::string> timer_log;
    LogTimer timer(timer_log);
    graph.execute(fake_cmd(), &timer);
    EXPECT_EQ(backend.log, (std::vector<std::string>{"barrier x2", "solve", "barrier x2", "shade",
                                                     "barrier x1", "barrier x1"}));
    EXPECT_EQ(timer_log,
              (std::vector<std::string>{"begin 0 solve", "end 0 solve", "begin 1 shade",
                                        "end 1 shade", "begin 2 use other", "end 2 use other"}));
    EXPECT_EQ(seen_image, graph.physical_image(field).image);
    EXPECT_EQ(seen_layout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    EXPECT_EQ(seen_extent.width, 960u);
    EXPECT_EQ(seen_extent.height, 540u);
    EXPECT_EQ(seen_view, imported_output().view);
    EXPECT_EQ(lookup_error, "pass 'shade' uses 'other' that it did not declare");
    // The recorded barriers are the planned ones, imports re-pointed on the way.
    ASSERT_EQ(backend.recorded.size(), 4u);
    EXPECT_EQ(backend.recorded[1].images.size(), 2u);
    // A new swapchain image each frame: re-point the import without recompiling.
    const VkImage swap = reinterpret_cast<VkImage>(static_cast<std::uintptr_t>(0x20000));
    const VkImageView swap_view =
        reinterpret_cast<VkImageView>(static_cast<std::uintptr_t>(0x20010));
    graph.set_imported_image(out, swap, swap_view);
    backend.recorded.clear();
    graph.execute(fake_cmd());
    EXPECT_EQ(seen_view, swap_view);
    bool found = false;
    for (const VkImageMemoryBarrier2& b : backend.recorded[1].images) {
        found = found || b.image == swap;
    }
    EXPECT_TRUE(found);
    EXPECT_EQ(backend.recorded.back().images[0].image, swap);
}

// --- physical resources -----------------------------------------------------------------------

TEST(RenderGraphResources, TransientsWithDisjointLifetimesShareAPhysicalImage) {
    FakeBackend backend;
    RenderGraph graph(backend);
    ImageHandle t1 = graph.create_image("t1", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
    ImageHandle t2 = graph.create_image("t2", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
    ImageHandle t3 = graph.create_image("t3", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
    ImageHandle u8 = graph.create_image("u8", ImageDesc::frame_relative(VK_FORMAT_R8_UNORM));
    ImageHandle out = graph.import_image("out", imported_output());
    graph.add_pass("A", PassKind::Compute,
                   [&](PassBuilder& b) { t1 = b.write(t1, Access::StorageWrite); }, {});
    graph.add_pass("B", PassKind::Compute,
                   [&](PassBuilder& b) {
                       b.read(t1, Access::Sampled);
                       t2 = b.write(t2, Access::StorageWrite);
                   },
                   {});
    graph.add_pass("C", PassKind::Compute,
                   [&](PassBuilder& b) {
                       b.read(t2, Access::Sampled);
                       t3 = b.write(t3, Access::StorageWrite);
                       u8 = b.write(u8, Access::StorageWrite);
                   },
                   {});
    graph.add_pass("D", PassKind::Compute,
                   [&](PassBuilder& b) {
                       b.read(t3, Access::Sampled);
                       b.read(u8, Access::Sampled);
                       out = b.write(out, Access::StorageWrite);
                   },
                   {});
    graph.compile(kFullHd);
    // t1 lives over A..B, t3 over C..D: one physical image; t2 overlaps both; u8 differs in format.
    EXPECT_EQ(graph.physical_image(t1).image, graph.physical_image(t3).image);
    EXPECT_NE(graph.physical_image(t1).image, graph.physical_image(t2).image);
    EXPECT_EQ(backend.created_images.size(), 3u);
    EXPECT_EQ(graph.physical_image_count(), 3u);
    EXPECT_EQ(graph.transient_memory_bytes(), VkDeviceSize{1920} * 1080 * (4 + 4 + 1));
    // The shared image's usage covers both uses.
    EXPECT_EQ(graph.image_usage(t1), VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT);
    // t3 takes over t1's memory: discard, after B's sampled read of t1 finished.
    const VkImageMemoryBarrier2* b = image_barrier(planned(graph, "C"), "t3");
    ASSERT_NE(b, nullptr);
    EXPECT_EQ(b->oldLayout, VK_IMAGE_LAYOUT_UNDEFINED);
    EXPECT_EQ(b->newLayout, VK_IMAGE_LAYOUT_GENERAL);
    EXPECT_NE(b->srcStageMask & VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, 0u);
    EXPECT_EQ(b->dstAccessMask, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
}

TEST(RenderGraphResources, ResizeRecreatesExactlyTheResolutionDependentResources) {
    FakeBackend backend;
    RenderGraph graph(backend);
    ImageHandle full = graph.create_image("full", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
    ImageHandle half =
        graph.create_image("half", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT, 0.5f));
    ImageHandle lut =
        graph.create_image("lut", ImageDesc::absolute(VK_FORMAT_R8G8B8A8_UNORM, {256, 1}));
    BufferHandle per_pixel = graph.create_buffer("per pixel", {16, 4, 0});
    BufferHandle fixed = graph.create_buffer("fixed", {4096, 0, 0});
    ImageHandle out = graph.import_image("out", imported_output());
    graph.add_pass("make", PassKind::Compute,
                   [&](PassBuilder& b) {
                       full = b.write(full, Access::StorageWrite);
                       half = b.write(half, Access::StorageWrite);
                       lut = b.write(lut, Access::StorageWrite);
                       per_pixel = b.write(per_pixel, Access::StorageWrite);
                       fixed = b.write(fixed, Access::StorageWrite);
                   },
                   {});
    graph.add_pass("use", PassKind::Compute,
                   [&](PassBuilder& b) {
                       b.read(full, Access::Sampled);
                       b.read(half, Access::Sampled);
                       b.read(lut, Access::Sampled);
                       b.read(per_pixel, Access::StorageRead);
                       b.read(fixed, Access::StorageRead);
                       out = b.write(out, Access::StorageWrite);
                   },
                   {});
    graph.compile(kFullHd);
    EXPECT_EQ(backend.created_images.size(), 3u);
    EXPECT_EQ(backend.created_buffers.size(), 2u);
    const VkImage lut_image = graph.physical_image(lut).image;
    const VkBuffer fixed_buffer = graph.physical_buffer(fixed).buffer;
    const VkImage full_image = graph.physical_image(full).image;

    graph.compile(kFullHd); // same extent: nothing re-created
    EXPECT_EQ(backend.created_images.size(), 3u);
    EXPECT_TRUE(backend.destroyed_images.empty());
    EXPECT_EQ(graph.physical_image(full).image, full_image);

    graph.compile({1280, 720});
    ASSERT_EQ(backend.destroyed_images.size(), 2u);
    std::set<std::uint32_t> destroyed_widths;
    for (const PhysicalImageDesc& d : backend.destroyed_images) {
        destroyed_widths.insert(d.extent.width);
    }
    EXPECT_EQ(destroyed_widths, (std::set<std::uint32_t>{1920, 960}));
    ASSERT_EQ(backend.created_images.size(), 5u);
    EXPECT_EQ(graph.image_extent(full).width, 1280u);
    EXPECT_EQ(graph.image_extent(half).height, 360u);
    EXPECT_EQ(graph.physical_image(lut).image, lut_image);
    ASSERT_EQ(backend.destroyed_buffers.size(), 1u);
    EXPECT_EQ(backend.destroyed_buffers[0].size, 16u + 4u * 1920 * 1080);
    EXPECT_EQ(backend.created_buffers.back().size, 16u + 4u * 1280 * 720);
    EXPECT_EQ(graph.physical_buffer(fixed).buffer, fixed_buffer);
    EXPECT_EQ(backend.live_images.size(), 3u);
    EXPECT_EQ(backend.live_buffers.size(), 2u);
}

TEST(RenderGraphResources, ResetKeepsPhysicalResourcesForARebuiltGraphAndDestructorFreesAll) {
    FakeBackend backend;
    {
        RenderGraph graph(backend);
        for (int frame = 0; frame < 3; ++frame) {
            graph.reset();
            ImageHandle a =
                graph.create_image("a", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
            ImageHandle out = graph.import_image("out", imported_output());
            graph.add_pass("make", PassKind::Compute,
                           [&](PassBuilder& b) { a = b.write(a, Access::StorageWrite); }, {});
            graph.add_pass("use", PassKind::Compute,
                           [&](PassBuilder& b) {
                               b.read(a, Access::Sampled);
                               out = b.write(out, Access::StorageWrite);
                           },
                           {});
            graph.compile(kFullHd);
            graph.execute(fake_cmd());
        }
        EXPECT_EQ(backend.created_images.size(), 1u);
        EXPECT_TRUE(backend.destroyed_images.empty());
    }
    EXPECT_EQ(backend.destroyed_images.size(), 1u);
    EXPECT_TRUE(backend.live_images.empty());
}

// --- graphviz and the planned V frame
// ---------------------------------------------------------------

struct VFrame {
    PassId mask, contour, init, resolve, composite;
    std::vector<PassId> steps;
};

// The screen-space V frame of DESIGN.md (steps 1-6) as the passes will declare it.
VFrame declare_v_frame(RenderGraph& graph, VkExtent2D extent) {
    VFrame f;
    BufferHandle vertices = graph.import_buffer("mesh vertices", imported_buffer(0x900, 1 << 20));
    BufferHandle indices = graph.import_buffer("mesh indices", imported_buffer(0x910, 1 << 20));
    ImageHandle mask =
        graph.create_image("mask", ImageDesc::frame_relative(VK_FORMAT_R8G8B8A8_UNORM));
    ImageHandle depth =
        graph.create_image("depth", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
    ImageHandle zbuffer =
        graph.create_image("zbuffer", ImageDesc::frame_relative(VK_FORMAT_D32_SFLOAT));
    PingPong jfa = graph.create_ping_pong("jfa", ImageDesc::frame_relative(VK_FORMAT_R32_UINT));
    ImageHandle v = graph.create_image("v", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
    ImageHandle out = graph.import_image("out", imported_output(extent));
    f.mask = graph.add_pass("mask", PassKind::Graphics,
                            [&](PassBuilder& b) {
                                b.read(vertices, Access::Vertex);
                                b.read(indices, Access::Index);
                                mask = b.write(mask, Access::ColorAttachment);
                                depth = b.write(depth, Access::ColorAttachment);
                                zbuffer = b.write(zbuffer, Access::DepthAttachment);
                            },
                            {});
    f.contour = graph.add_pass("contour", PassKind::Compute,
                               [&](PassBuilder& b) {
                                   b.read(vertices, Access::StorageRead);
                                   b.read(depth, Access::Sampled);
                                   mask = b.write(mask, Access::StorageReadWrite);
                               },
                               {});
    f.init = graph.add_pass("jfa init", PassKind::Compute,
                            [&](PassBuilder& b) {
                                b.read(mask, Access::StorageRead);
                                b.read(depth, Access::Sampled);
                                jfa.advance(b.write(jfa.target(), Access::StorageWrite));
                            },
                            {});
    const std::uint32_t n = std::max(extent.width, extent.height);
    const auto steps = static_cast<std::uint32_t>(std::bit_width(n - 1));
    for (std::uint32_t i = 0; i < steps; ++i) {
        f.steps.push_back(
            graph.add_pass("jfa step " + std::to_string(1u << (steps - 1 - i)), PassKind::Compute,
                           [&](PassBuilder& b) {
                               b.read(jfa.current(), Access::StorageRead);
                               b.read(depth, Access::Sampled);
                               jfa.advance(b.write(jfa.target(), Access::StorageWrite));
                           },
                           {}));
    }
    f.resolve = graph.add_pass("v resolve", PassKind::Compute,
                               [&](PassBuilder& b) {
                                   b.read(jfa.current(), Access::StorageRead);
                                   b.read(depth, Access::Sampled);
                                   v = b.write(v, Access::StorageWrite);
                               },
                               {});
    f.composite = graph.add_pass("composite", PassKind::Compute,
                                 [&](PassBuilder& b) {
                                     b.read(v, Access::Sampled);
                                     b.read(mask, Access::Sampled);
                                     out = b.write(out, Access::StorageWrite);
                                 },
                                 {});
    return f;
}

TEST(RenderGraphDump, GraphvizHasPassesResourcesAndLabelledEdges) {
    FakeBackend backend;
    RenderGraph graph(backend);
    ImageHandle a =
        graph.create_image("field \"A\"", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
    ImageHandle unused =
        graph.create_image("unused", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
    ImageHandle out = graph.import_image("out", imported_output());
    graph.add_pass("make", PassKind::Compute,
                   [&](PassBuilder& b) { a = b.write(a, Access::StorageWrite); }, {});
    graph.add_pass("orphan", PassKind::Compute,
                   [&](PassBuilder& b) { unused = b.write(unused, Access::StorageWrite); }, {});
    graph.add_pass("show", PassKind::Graphics,
                   [&](PassBuilder& b) {
                       b.read(a, Access::Sampled);
                       out = b.write(out, Access::ColorAttachment);
                   },
                   {});
    graph.compile(kFullHd);
    const std::string dot = graph.to_graphviz();
    EXPECT_EQ(dot.rfind("digraph render_graph {\n", 0), 0u);
    EXPECT_EQ(dot.substr(dot.size() - 2), "}\n");
    for (const char* needle : {
             "p0 [shape=box, label=\"make\\n(compute)\"];",
             "p1 [shape=box, label=\"orphan\\n(compute, culled)\", style=dashed",
             "p2 [shape=box, label=\"show\\n(graphics)\"];",
             "r0_v1 [shape=ellipse, label=\"field \\\"A\\\" v1\"];",
             "r2_v0 [shape=ellipse, label=\"out v0\", peripheries=2];",
             "p0 -> r0_v1 [label=\"storage write\"];",
             "r0_v1 -> p2 [label=\"sampled\"];",
             "p2 -> r2_v1 [label=\"colour attachment\"];",
         }) {
        EXPECT_NE(dot.find(needle), std::string::npos) << "missing: " << needle << "\n" << dot;
    }
}

TEST(RenderGraphDump, VFramePlanSnapshot) {
    FakeBackend backend;
    RenderGraph graph(backend);
    const VFrame f = declare_v_frame(graph, {1920, 1080});
    graph.compile({1920, 1080});
    ASSERT_EQ(f.steps.size(), 11u);
    // Reviewed by hand: first uses discard (UNDEFINED) and wait for the previous frame's last use
    // of the physical image; the RAR reads of depth after the contour pass need nothing; every
    // JFA step has a RAW barrier on the image it reads and a WAR+WAW barrier on the one it writes.
    const std::string expected = R"(frame 1920x1080
resources:
  buffer mesh vertices: 1048576 bytes, imported
  buffer mesh indices: 1048576 bytes, imported
  image mask: R8G8B8A8_UNORM 1920x1080, physical image 0
  image depth: R32_SFLOAT 1920x1080, physical image 1
  image zbuffer: D32_SFLOAT 1920x1080, physical image 2
  image jfa[0]: R32_UINT 1920x1080, physical image 3
  image jfa[1]: R32_UINT 1920x1080, physical image 4
  image v: R32_SFLOAT 1920x1080, physical image 5
  image out: R8G8B8A8_UNORM 1920x1080, imported
passes:
  0 mask (graphics)
    image mask: UNDEFINED -> COLOR_ATTACHMENT_OPTIMAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COLOR_ATTACHMENT_OUTPUT / COLOR_ATTACHMENT_READ|COLOR_ATTACHMENT_WRITE
    image depth: UNDEFINED -> COLOR_ATTACHMENT_OPTIMAL | src COLOR_ATTACHMENT_OUTPUT|COMPUTE_SHADER / COLOR_ATTACHMENT_WRITE | dst COLOR_ATTACHMENT_OUTPUT / COLOR_ATTACHMENT_READ|COLOR_ATTACHMENT_WRITE
    image zbuffer: UNDEFINED -> DEPTH_ATTACHMENT_OPTIMAL | src EARLY_FRAGMENT_TESTS|LATE_FRAGMENT_TESTS / DEPTH_STENCIL_ATTACHMENT_WRITE | dst EARLY_FRAGMENT_TESTS|LATE_FRAGMENT_TESTS / DEPTH_STENCIL_ATTACHMENT_READ|DEPTH_STENCIL_ATTACHMENT_WRITE
  1 contour (compute)
    image depth: COLOR_ATTACHMENT_OPTIMAL -> SHADER_READ_ONLY_OPTIMAL | src COLOR_ATTACHMENT_OUTPUT / COLOR_ATTACHMENT_WRITE | dst COMPUTE_SHADER / SHADER_SAMPLED_READ
    image mask: COLOR_ATTACHMENT_OPTIMAL -> GENERAL | src COLOR_ATTACHMENT_OUTPUT / COLOR_ATTACHMENT_WRITE | dst COMPUTE_SHADER / SHADER_STORAGE_READ|SHADER_STORAGE_WRITE
  2 jfa init (compute)
    image mask: GENERAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COMPUTE_SHADER / SHADER_STORAGE_READ
    image jfa[0]: UNDEFINED -> GENERAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COMPUTE_SHADER / SHADER_STORAGE_WRITE
  3 jfa step 1024 (compute)
    image jfa[0]: GENERAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COMPUTE_SHADER / SHADER_STORAGE_READ
    image jfa[1]: UNDEFINED -> GENERAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COMPUTE_SHADER / SHADER_STORAGE_WRITE
  4 jfa step 512 (compute)
    image jfa[1]: GENERAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COMPUTE_SHADER / SHADER_STORAGE_READ
    image jfa[0]: GENERAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COMPUTE_SHADER / SHADER_STORAGE_WRITE
  5 jfa step 256 (compute)
    image jfa[0]: GENERAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COMPUTE_SHADER / SHADER_STORAGE_READ
    image jfa[1]: GENERAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COMPUTE_SHADER / SHADER_STORAGE_WRITE
  6 jfa step 128 (compute)
    image jfa[1]: GENERAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COMPUTE_SHADER / SHADER_STORAGE_READ
    image jfa[0]: GENERAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COMPUTE_SHADER / SHADER_STORAGE_WRITE
  7 jfa step 64 (compute)
    image jfa[0]: GENERAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COMPUTE_SHADER / SHADER_STORAGE_READ
    image jfa[1]: GENERAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COMPUTE_SHADER / SHADER_STORAGE_WRITE
  8 jfa step 32 (compute)
    image jfa[1]: GENERAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COMPUTE_SHADER / SHADER_STORAGE_READ
    image jfa[0]: GENERAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COMPUTE_SHADER / SHADER_STORAGE_WRITE
  9 jfa step 16 (compute)
    image jfa[0]: GENERAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COMPUTE_SHADER / SHADER_STORAGE_READ
    image jfa[1]: GENERAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COMPUTE_SHADER / SHADER_STORAGE_WRITE
  10 jfa step 8 (compute)
    image jfa[1]: GENERAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COMPUTE_SHADER / SHADER_STORAGE_READ
    image jfa[0]: GENERAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COMPUTE_SHADER / SHADER_STORAGE_WRITE
  11 jfa step 4 (compute)
    image jfa[0]: GENERAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COMPUTE_SHADER / SHADER_STORAGE_READ
    image jfa[1]: GENERAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COMPUTE_SHADER / SHADER_STORAGE_WRITE
  12 jfa step 2 (compute)
    image jfa[1]: GENERAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COMPUTE_SHADER / SHADER_STORAGE_READ
    image jfa[0]: GENERAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COMPUTE_SHADER / SHADER_STORAGE_WRITE
  13 jfa step 1 (compute)
    image jfa[0]: GENERAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COMPUTE_SHADER / SHADER_STORAGE_READ
    image jfa[1]: GENERAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COMPUTE_SHADER / SHADER_STORAGE_WRITE
  14 v resolve (compute)
    image jfa[1]: GENERAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COMPUTE_SHADER / SHADER_STORAGE_READ
    image v: UNDEFINED -> GENERAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COMPUTE_SHADER / SHADER_STORAGE_WRITE
  15 composite (compute)
    image v: GENERAL -> SHADER_READ_ONLY_OPTIMAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COMPUTE_SHADER / SHADER_SAMPLED_READ
    image mask: GENERAL -> SHADER_READ_ONLY_OPTIMAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst COMPUTE_SHADER / SHADER_SAMPLED_READ
    image out: UNDEFINED -> GENERAL | src NONE / NONE | dst COMPUTE_SHADER / SHADER_STORAGE_WRITE
final:
    image out: GENERAL -> TRANSFER_SRC_OPTIMAL | src COMPUTE_SHADER / SHADER_STORAGE_WRITE | dst TRANSFER / TRANSFER_READ
)";
    const std::string plan = graph.describe_plan();
    EXPECT_EQ(plan, expected) << plan;
}

TEST(RenderGraphAliasing, VFrameImagesWithDisjointLifetimesShareMemory) {
    const VkDeviceSize plane = VkDeviceSize{1920} * 1080 * 4; // 8294400 = 2025 * 4096
    VkDeviceSize without = 0;
    {
        AliasingFakeBackend backend;
        RenderGraph graph(backend);
        graph.set_memory_aliasing(false);
        declare_v_frame(graph, kFullHd);
        graph.compile(kFullHd);
        EXPECT_FALSE(graph.memory_aliasing_active());
        without = graph.transient_memory_bytes();
        EXPECT_EQ(without, 6 * plane); // mask, depth, zbuffer, jfa[0], jfa[1], v
    }
    AliasingFakeBackend backend;
    RenderGraph graph(backend);
    declare_v_frame(graph, kFullHd);
    graph.compile(kFullHd);
    ASSERT_TRUE(graph.memory_aliasing_active());
    // zbuffer lives in the mask pass only, jfa[0] from the init to step 1, v after: one block.
    EXPECT_EQ(graph.memory_block_count(), 4u);
    EXPECT_EQ(graph.transient_memory_bytes(), 4 * plane);
    EXPECT_EQ(backend.allocated.size(), 4u);
    // Every image lives in some block; find zbuffer's, jfa[0]'s and v's through the plan listing.
    EXPECT_EQ(backend.memory_of.size(), 6u);
    const std::string plan = graph.describe_plan();
    EXPECT_NE(plan.find("image zbuffer: D32_SFLOAT 1920x1080, physical image 2 in memory block 2"),
              std::string::npos)
        << plan;
    EXPECT_NE(plan.find("image jfa[0]: R32_UINT 1920x1080, physical image 3 in memory block 2"),
              std::string::npos);
    EXPECT_NE(plan.find("image v: R32_SFLOAT 1920x1080, physical image 5 in memory block 2"),
              std::string::npos);
    // jfa[0] takes over zbuffer's memory: a global barrier after the depth writes, and the
    // discard transition of the new image.
    const PlannedPass& init = planned(graph, "jfa init");
    const VkMemoryBarrier2* m = execution_barrier(init, "jfa[0]");
    ASSERT_NE(m, nullptr);
    const VkPipelineStageFlags2 tests =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    EXPECT_EQ(m->srcStageMask, tests);
    EXPECT_EQ(m->srcAccessMask, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
    EXPECT_EQ(m->dstStageMask, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    EXPECT_EQ(m->dstAccessMask, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    const VkImageMemoryBarrier2* i = image_barrier(init, "jfa[0]");
    ASSERT_NE(i, nullptr);
    EXPECT_EQ(i->oldLayout, VK_IMAGE_LAYOUT_UNDEFINED);
    EXPECT_EQ(i->srcStageMask, tests);
    // v after jfa[0] (last read by the final step, written by the one before).
    const VkMemoryBarrier2* mv = execution_barrier(planned(graph, "v resolve"), "v");
    ASSERT_NE(mv, nullptr);
    EXPECT_EQ(mv->srcStageMask, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    EXPECT_EQ(mv->srcAccessMask, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    // Next frame: zbuffer's first use follows v's last use (composite's sampled read).
    const VkMemoryBarrier2* mz = execution_barrier(planned(graph, "mask"), "zbuffer");
    ASSERT_NE(mz, nullptr);
    EXPECT_EQ(mz->srcStageMask, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    // Images that never share memory with another image get no such barrier.
    EXPECT_EQ(execution_barrier(planned(graph, "mask"), "mask"), nullptr);
    EXPECT_EQ(execution_barrier(planned(graph, "jfa step 1024"), "jfa[1]"), nullptr);
}

TEST(RenderGraphAliasing, ResizeReallocatesOnlyResolutionDependentBlocks) {
    AliasingFakeBackend backend;
    {
        RenderGraph graph(backend);
        ImageHandle a = graph.create_image("a", ImageDesc::frame_relative(VK_FORMAT_R32_SFLOAT));
        ImageHandle b = graph.create_image("b", ImageDesc::frame_relative(VK_FORMAT_R8_UNORM));
        ImageHandle lut =
            graph.create_image("lut", ImageDesc::absolute(VK_FORMAT_R32_SFLOAT, {1920, 1080}));
        ImageHandle out = graph.import_image("out", imported_output());
        graph.add_pass("make a", PassKind::Compute,
                       [&](PassBuilder& p) { a = p.write(a, Access::StorageWrite); }, {});
        graph.add_pass("a to b", PassKind::Compute,
                       [&](PassBuilder& p) {
                           p.read(a, Access::Sampled);
                           b = p.write(b, Access::StorageWrite);
                           lut = p.write(lut, Access::StorageWrite);
                       },
                       {});
        graph.add_pass("b to out", PassKind::Compute,
                       [&](PassBuilder& p) {
                           p.read(b, Access::Sampled);
                           p.read(lut, Access::Sampled);
                           out = p.write(out, Access::StorageWrite);
                       },
                       {});
        graph.compile(kFullHd);
        // a (A..B) and b (B..C) overlap; lut is absolute: never with the frame-relative ones.
        EXPECT_EQ(graph.memory_block_count(), 3u);
        graph.compile(kFullHd);
        EXPECT_EQ(backend.allocated.size(), 3u);
        EXPECT_EQ(backend.freed, 0);
        const VkImage lut_image = graph.physical_image(lut).image;
        graph.compile({640, 480});
        EXPECT_EQ(backend.freed, 2);
        ASSERT_EQ(backend.allocated.size(), 5u);
        EXPECT_EQ(backend.allocated[3], VkDeviceSize{640} * 480 * 4);
        EXPECT_EQ(backend.allocated[4], VkDeviceSize{640} * 480); // a multiple of 4 KiB
        EXPECT_EQ(graph.physical_image(lut).image, lut_image);
        EXPECT_EQ(backend.live_memory.size(), 3u);
    }
    EXPECT_TRUE(backend.live_memory.empty());
    EXPECT_TRUE(backend.live_images.empty());
}

} // namespace
} // namespace ramus::engine

namespace ramus::engine {
namespace {

// A frame declared anew every frame (new execute callbacks, new imported handles) with the same
// shape is compiled once; a change of shape or size plans again.
void declare_reused_frame(RenderGraph& graph, std::uintptr_t output, VkFormat field_format,
                          int* executed) {
    ImageHandle field = graph.create_image("field", ImageDesc::frame_relative(field_format));
    ImportedImage target = imported_output();
    target.image = reinterpret_cast<VkImage>(output);
    ImageHandle out = graph.import_image("out", target);
    graph.add_pass(
        "solve", PassKind::Compute,
        [&](PassBuilder& b) { field = b.write(field, Access::StorageWrite); },
        [executed](PassContext&) { ++*executed; });
    graph.add_pass(
        "shade", PassKind::Graphics,
        [&](PassBuilder& b) {
            b.read(field, Access::Sampled);
            out = b.write(out, Access::ColorAttachment);
        },
        [executed](PassContext&) { ++*executed; });
}

TEST(RenderGraphPlanReuse, SameShapeIsCompiledOnceAndRecordsTheNewImportsAndCallbacks) {
    FakeBackend backend;
    RenderGraph graph(backend);
    int first = 0, second = 0;
    declare_reused_frame(graph, 0x20000, VK_FORMAT_R32_SFLOAT, &first);
    graph.compile(kFullHd);
    EXPECT_FALSE(graph.plan_reused());
    const std::string plan = graph.describe_plan();
    graph.execute(fake_cmd());
    EXPECT_EQ(first, 2);

    graph.reset();
    declare_reused_frame(graph, 0x30000, VK_FORMAT_R32_SFLOAT, &second);
    graph.compile(kFullHd);
    EXPECT_TRUE(graph.plan_reused());
    EXPECT_EQ(graph.plans_built(), 1u);
    EXPECT_EQ(graph.describe_plan(), plan);
    backend.recorded.clear();
    graph.execute(fake_cmd());
    EXPECT_EQ(first, 2); // the old callbacks are gone
    EXPECT_EQ(second, 2);
    // The output's barrier names this frame's image.
    bool saw_new_output = false;
    for (const auto& r : backend.recorded) {
        for (const VkImageMemoryBarrier2& b : r.images) {
            EXPECT_NE(b.image, reinterpret_cast<VkImage>(std::uintptr_t{0x20000}));
            saw_new_output =
                saw_new_output || b.image == reinterpret_cast<VkImage>(std::uintptr_t{0x30000});
        }
    }
    EXPECT_TRUE(saw_new_output);

    // Another format (shape), then another size: planned again.
    graph.reset();
    declare_reused_frame(graph, 0x30000, VK_FORMAT_R16_SFLOAT, &second);
    graph.compile(kFullHd);
    EXPECT_FALSE(graph.plan_reused());
    EXPECT_EQ(graph.plans_built(), 2u);
    graph.reset();
    declare_reused_frame(graph, 0x30000, VK_FORMAT_R16_SFLOAT, &second);
    graph.compile({640, 480});
    EXPECT_FALSE(graph.plan_reused());
    EXPECT_EQ(graph.plans_built(), 3u);
}

} // namespace
} // namespace ramus::engine
