#include "passes/frame/frame_dump.h"

#include "engine/core/error.h"
#include "engine/core/png_io.h"
#include "engine/image/pfm.h"
#include "engine/vulkan/transfer.h"

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

namespace ramus::frame {

FrameDump add_frame_dump(engine::Context& context, engine::RenderGraph& graph,
                         const FrameOutputs& frame, VkExtent2D extent) {
    const VkDeviceSize n = VkDeviceSize(extent.width) * extent.height;
    const std::array<std::pair<engine::ImageHandle, VkDeviceSize>, 6> sources = {
        std::pair{frame.contour.mask, n},
        std::pair{frame.mask_depth.depth, 4 * n},
        std::pair{frame.contour.v_depth, 4 * n},
        std::pair{frame.jfa.seeds, 4 * n},
        std::pair{frame.v.v, 4 * n},
        std::pair{frame.mask_depth.attribute, 4 * n}};
    FrameDump dump;
    dump.extent = extent;
    std::vector<engine::BufferHandle> handles;
    for (std::size_t i = 0; i < sources.size(); ++i) {
        dump.buffers.emplace_back(context, sources[i].second, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                  engine::MemoryUsage::Readback);
        engine::ImportedBuffer ib{};
        ib.buffer = dump.buffers.back().handle();
        ib.size = dump.buffers.back().size();
        ib.final.stages = VK_PIPELINE_STAGE_2_HOST_BIT;
        ib.final.access = VK_ACCESS_2_HOST_READ_BIT;
        handles.push_back(graph.import_buffer("dump." + std::to_string(i), ib));
    }
    graph.add_pass(
        "dump", engine::PassKind::Transfer,
        [&](engine::PassBuilder& b) {
            for (std::size_t i = 0; i < sources.size(); ++i) {
                b.read(sources[i].first, engine::Access::TransferSrc);
                handles[i] = b.write(handles[i], engine::Access::TransferDst);
            }
        },
        [sources, handles](engine::PassContext& ctx) {
            for (std::size_t i = 0; i < sources.size(); ++i) {
                engine::cmd_copy_image_to_buffer(
                    ctx.command_buffer(), ctx.image(sources[i].first), VK_IMAGE_ASPECT_COLOR_BIT,
                    ctx.image_extent(sources[i].first), ctx.buffer(handles[i]));
            }
        });
    return dump;
}

void write_frame_dump(const FrameDump& dump, const std::filesystem::path& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) {
        throw engine::Error("cannot create directory " + dir.string() + ": " + ec.message());
    }
    const std::uint32_t width = dump.extent.width, height = dump.extent.height;
    const int w = int(width), h = int(height);
    const std::size_t n = std::size_t(width) * height;
    std::vector<std::uint8_t> mask(n);
    std::memcpy(mask.data(), dump.buffers[0].mapped(), n);
    // mask.png: 0 background, 128 surface, 255 contour.
    for (std::uint8_t& m : mask) {
        m = m >= 192 ? 255 : (m >= 64 ? 128 : 0);
    }
    engine::write_png(dir / "mask.png", width, height, 1, mask);
    std::vector<float> f(n);
    std::memcpy(f.data(), dump.buffers[1].mapped(), 4 * n);
    engine::image::write_pfm(dir / "depth.pfm", w, h, f,
                             "ramus depth: linear view depth, background = 0");
    std::memcpy(f.data(), dump.buffers[2].mapped(), 4 * n);
    engine::image::write_pfm(dir / "contour_depth.pfm", w, h, f,
                             "ramus contour_depth: linear view depth of the contour geometry on "
                             "contour pixels, the surface depth elsewhere, background = 0");
    std::vector<std::uint32_t> seeds(n);
    std::memcpy(seeds.data(), dump.buffers[3].mapped(), 4 * n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t s = seeds[i];
        const float dx = float(s & 0xffffu) - float(i % width);
        const float dy = float(s >> 16) - float(i / width);
        f[i] = s == 0xffffffffu ? std::numeric_limits<float>::infinity()
                                : std::sqrt(dx * dx + dy * dy);
    }
    engine::image::write_pfm(dir / "seed.pfm", w, h, f,
                             "ramus seed: pixel distance to the chosen JFA seed, +inf none");
    std::memcpy(f.data(), dump.buffers[4].mapped(), 4 * n);
    engine::image::write_pfm(dir / "v.pfm", w, h, f,
                             "ramus v: V (world units), 0 on contour pixels, +inf no seed");
    std::memcpy(f.data(), dump.buffers[5].mapped(), 4 * n);
    engine::image::write_pfm(dir / "u.pfm", w, h, f, "ramus u: U, background = 0");
}

} // namespace ramus::frame
