#pragma once
// Runs the screen-space V passes (add_jfa_pass + add_v_resolve_pass) on lavapipe with validation
// for images uploaded directly (a mask and a linear depth image), and reads the results back.
#include "engine/graph/render_graph.h"
#include "engine/image/tube_scene.h"
#include "engine/vulkan/buffer.h"
#include "engine/vulkan/context.h"
#include "engine/vulkan/graph_backend.h"
#include "engine/vulkan/image.h"
#include "engine/vulkan/transfer.h"
#include "passes/jfa_pass.h"
#include "passes/v_resolve_pass.h"

#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace ramus::test {

struct VFrame {
    int width = 0, height = 0;
    std::vector<std::uint32_t> seeds; ///< packed x | y << 16, 0xffffffff none
    std::vector<float> keys;
    std::vector<float> v;
    std::uint32_t steps = 0;

    bool has_seed(std::size_t i) const { return seeds[i] != 0xffffffffu; }
    int seed_x(std::size_t i) const { return int(seeds[i] & 0xffffu); }
    int seed_y(std::size_t i) const { return int(seeds[i] >> 16); }
    std::size_t seed_index(std::size_t i) const {
        return std::size_t(seed_y(i)) * width + seed_x(i);
    }
    float seed_distance(std::size_t i) const {
        const float dx = float(seed_x(i)) - float(i % width);
        const float dy = float(seed_y(i)) - float(i / width);
        return std::sqrt(dx * dx + dy * dy);
    }
};

/// One Vulkan context with validation and the kernels, shared by a test's frames.
class VRunner {
public:
    VRunner()
        : ctx_(engine::ContextConfig{}.validation(true)), backend_(ctx_), jfa_(ctx_), vres_(ctx_) {}
    engine::Context& context() { return ctx_; }

    /// Runs a frame for the mask (0/128/255) and depth images on `graph` (a fresh one if null;
    /// a given graph is reset and re-declared, as a resize does).
    VFrame run(int w, int h, std::span<const std::uint8_t> mask, std::span<const float> depth,
               passes::JfaParams jfa, passes::PixelScale scale = {0.0f, 1.0f},
               engine::RenderGraph* graph = nullptr) {
        const VkExtent2D extent{std::uint32_t(w), std::uint32_t(h)};
        jfa.extent = extent;
        engine::Image mask_img(ctx_,
                               {VK_FORMAT_R8_UNORM, extent,
                                VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT});
        engine::Image depth_img(ctx_,
                                {VK_FORMAT_R32_SFLOAT, extent,
                                 VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT});
        engine::upload_image(ctx_, mask_img, std::as_bytes(mask),
                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        engine::upload_image(ctx_, depth_img, std::as_bytes(depth),
                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        const VkDeviceSize bytes = VkDeviceSize(w) * h * 4;
        engine::Buffer rb_seeds(ctx_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                engine::MemoryUsage::Readback);
        engine::Buffer rb_keys(ctx_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                               engine::MemoryUsage::Readback);
        engine::Buffer rb_v(ctx_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                            engine::MemoryUsage::Readback);

        std::optional<engine::RenderGraph> own;
        if (!graph) {
            own.emplace(backend_);
            graph = &*own;
        } else {
            graph->reset();
        }
        engine::RenderGraph& g = *graph;
        const engine::ResourceState sampled{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                            VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_NONE};
        auto import = [&](const char* name, engine::Image& img) {
            engine::ImportedImage ii;
            ii.image = img.handle();
            ii.view = img.view();
            ii.format = img.format();
            ii.extent = extent;
            ii.initial = sampled;
            ii.final = sampled;
            return g.import_image(name, ii);
        };
        const engine::ResourceState host{VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT,
                                         VK_ACCESS_2_HOST_READ_BIT};
        auto import_buf = [&](const char* name, engine::Buffer& b) {
            engine::ImportedBuffer ib;
            ib.buffer = b.handle();
            ib.size = b.size();
            ib.initial = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE};
            ib.final = host;
            return g.import_buffer(name, ib);
        };
        const auto mask_h = import("mask", mask_img);
        const auto depth_h = import("depth", depth_img);
        const passes::JfaOutputs out = passes::add_jfa_pass(g, jfa_, jfa, {mask_h, depth_h});
        const passes::VResolveOutputs vo = passes::add_v_resolve_pass(
            g, vres_, {extent, scale, out.key_depth_ref, out.key_exponent}, {out.seeds, out.keys});
        struct Rb {
            engine::ImageHandle seeds, keys, v;
            engine::BufferHandle b0, b1, b2;
        };
        auto b0 = import_buf("rb.seeds", rb_seeds);
        auto b1 = import_buf("rb.keys", rb_keys);
        auto b2 = import_buf("rb.v", rb_v);
        g.add_pass<Rb>(
            "readback", engine::PassKind::Transfer,
            [&](engine::PassBuilder& b, Rb& d) {
                d.seeds = b.read(out.seeds, engine::Access::TransferSrc);
                d.keys = b.read(out.keys, engine::Access::TransferSrc);
                d.v = b.read(vo.v, engine::Access::TransferSrc);
                d.b0 = b.write(b0, engine::Access::TransferDst);
                d.b1 = b.write(b1, engine::Access::TransferDst);
                d.b2 = b.write(b2, engine::Access::TransferDst);
            },
            [extent](engine::PassContext& ctx, const Rb& d) {
                VkCommandBuffer cmd = ctx.command_buffer();
                engine::cmd_copy_image_to_buffer(cmd, ctx.image(d.seeds), VK_IMAGE_ASPECT_COLOR_BIT,
                                                 extent, ctx.buffer(d.b0));
                engine::cmd_copy_image_to_buffer(cmd, ctx.image(d.keys), VK_IMAGE_ASPECT_COLOR_BIT,
                                                 extent, ctx.buffer(d.b1));
                engine::cmd_copy_image_to_buffer(cmd, ctx.image(d.v), VK_IMAGE_ASPECT_COLOR_BIT,
                                                 extent, ctx.buffer(d.b2));
            });
        g.compile(extent);
        ctx_.submit_once([&](VkCommandBuffer cmd) { g.execute(cmd); });
        VFrame f;
        f.width = w;
        f.height = h;
        f.steps = out.steps;
        const std::size_t n = std::size_t(w) * h;
        f.seeds.resize(n);
        f.keys.resize(n);
        f.v.resize(n);
        std::memcpy(f.seeds.data(), rb_seeds.mapped(), n * 4);
        std::memcpy(f.keys.data(), rb_keys.mapped(), n * 4);
        std::memcpy(f.v.data(), rb_v.mapped(), n * 4);
        last_transient_bytes_ = g.transient_memory_bytes();
        return f;
    }

    VFrame run(const engine::image::TubeScene& s, const passes::JfaParams& jfa,
               passes::PixelScale scale = {0.0f, 1.0f}, engine::RenderGraph* graph = nullptr) {
        return run(s.width, s.height, s.mask, s.depth, jfa, scale, graph);
    }

    engine::GraphBackend& backend() { return backend_; }
    VkDeviceSize last_transient_bytes() const { return last_transient_bytes_; }

    void expect_validation_clean() {
        EXPECT_EQ(ctx_.validation_message_count(), 0u);
        for (const auto& m : ctx_.validation_messages()) {
            ADD_FAILURE() << m;
        }
    }

private:
    engine::Context ctx_;
    engine::VulkanGraphBackend backend_;
    passes::JfaKernels jfa_;
    passes::VResolveKernels vres_;
    VkDeviceSize last_transient_bytes_ = 0;
};

} // namespace ramus::test
