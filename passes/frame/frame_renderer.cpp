#include "passes/frame/frame_renderer.h"

#include "assets/embedded.h"
#include "engine/core/error.h"
#include "engine/core/png_io.h"
#include "engine/vulkan/barriers.h"
#include "engine/vulkan/context.h"
#include "engine/vulkan/descriptors.h"
#include "engine/vulkan/pipeline.h"
#include "engine/vulkan/transfer.h"
#include "passes/frame/frame_dump.h"
#include "passes/frame/v_history.h"

#include <algorithm>
#include <cstring>

namespace ramus::frame {

using Clock = std::chrono::steady_clock;

namespace {

double ms_between(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

// Reads whole storage buffers back through a compute copy (the GPU mesh's buffers have no
// TRANSFER_SRC usage).
std::vector<std::uint32_t> read_storage_words(engine::Context& context, VkBuffer src,
                                              std::uint32_t words) {
    const engine::UniqueDescriptorSetLayout layout =
        engine::DescriptorLayoutBuilder()
            .binding(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT)
            .binding(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT)
            .build(context);
    const engine::Pipeline pipeline = engine::ComputePipelineBuilder()
                                          .shader("buffer_copy.comp")
                                          .set_layout(layout.get())
                                          .push_constants(sizeof(std::uint32_t))
                                          .build(context);
    engine::DescriptorPool pool(context, 1, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2}});
    const VkDescriptorSet set = pool.allocate(layout.get());
    engine::Buffer dst(context, VkDeviceSize{words} * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                       engine::MemoryUsage::Readback);
    engine::DescriptorWriter()
        .storage_buffer(0, src, 0, VkDeviceSize{words} * 4)
        .storage_buffer(1, dst.handle())
        .update(context, set);
    context.submit_once([&](VkCommandBuffer cmd) {
        pipeline.bind(cmd);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout(), 0, 1, &set,
                                0, nullptr);
        vkCmdPushConstants(cmd, pipeline.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(words),
                           &words);
        vkCmdDispatch(cmd, std::min<std::uint32_t>((words + 63) / 64, 4096), 1, 1);
        engine::cmd_memory_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                   VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                                   VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    });
    std::vector<std::uint32_t> out(words);
    std::memcpy(out.data(), dst.mapped(), std::size_t{words} * 4);
    return out;
}

// Copies `colour` into a host-visible buffer; the graph makes the copy visible to the host.
void add_readback_pass(engine::RenderGraph& graph, engine::ImageHandle colour,
                       const engine::Buffer& buffer) {
    engine::ImportedBuffer host{};
    host.buffer = buffer.handle();
    host.size = buffer.size();
    host.final.stages = VK_PIPELINE_STAGE_2_HOST_BIT;
    host.final.access = VK_ACCESS_2_HOST_READ_BIT;
    engine::BufferHandle readback = graph.import_buffer("readback", host);
    graph.add_pass(
        "readback", engine::PassKind::Transfer,
        [&](engine::PassBuilder& b) {
            b.read(colour, engine::Access::TransferSrc);
            readback = b.write(readback, engine::Access::TransferDst);
        },
        [colour, readback](engine::PassContext& ctx) {
            engine::cmd_copy_image_to_buffer(ctx.command_buffer(), ctx.image(colour),
                                             VK_IMAGE_ASPECT_COLOR_BIT, ctx.image_extent(colour),
                                             ctx.buffer(readback));
        });
}

// Blits `colour` into the target image (same size; the blit converts RGBA8 to e.g. BGRA8).
void add_present_pass(engine::RenderGraph& graph, engine::ImageHandle colour,
                      const FrameTarget& target) {
    engine::ImportedImage image{};
    image.image = target.image;
    image.format = target.format;
    image.extent = target.extent;
    image.initial = {VK_IMAGE_LAYOUT_UNDEFINED, target.initial_stages, VK_ACCESS_2_NONE};
    image.final = {target.final_layout, target.final_stages, target.final_access};
    engine::ImageHandle out = graph.import_image("target", image);
    graph.add_pass(
        "present", engine::PassKind::Transfer,
        [&](engine::PassBuilder& b) {
            b.read(colour, engine::Access::TransferSrc);
            out = b.write(out, engine::Access::TransferDst);
        },
        [colour, out](engine::PassContext& ctx) {
            const VkExtent2D e = ctx.image_extent(colour);
            VkImageBlit2 region{};
            region.sType = VK_STRUCTURE_TYPE_IMAGE_BLIT_2;
            region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            region.srcOffsets[1] = {std::int32_t(e.width), std::int32_t(e.height), 1};
            region.dstOffsets[1] = region.srcOffsets[1];
            VkBlitImageInfo2 blit{};
            blit.sType = VK_STRUCTURE_TYPE_BLIT_IMAGE_INFO_2;
            blit.srcImage = ctx.image(colour);
            blit.srcImageLayout = ctx.image_layout(colour);
            blit.dstImage = ctx.image(out);
            blit.dstImageLayout = ctx.image_layout(out);
            blit.regionCount = 1;
            blit.pRegions = &region;
            blit.filter = VK_FILTER_NEAREST;
            vkCmdBlitImage2(ctx.command_buffer(), &blit);
        });
}

} // namespace

/// A submitted frame until take().
struct FrameRenderer::Pending {
    std::uint64_t frame = 0;
    std::uint32_t slot = 0;
    std::uint32_t width = 0, height = 0;
    bool readback = false;
    Clock::time_point start;
    double cpu_ms = 0.0;
    engine::CameraMatrices camera;
    std::filesystem::path dump_dir;
    std::optional<FrameDump> dump;
    bool surface = false;
};

FrameRenderer::FrameRenderer(engine::Context& context)
    : context_(context), backend_(context), kernels_(context),
      loop_(std::make_unique<engine::FrameLoop>(context, 64)),
      graph_(std::make_unique<engine::RenderGraph>(backend_)) {}

FrameRenderer::~FrameRenderer() {
    // Frames in flight finish before their buffers and the graph's resources go.
    try {
        loop_->wait_idle();
    } catch (const engine::Error&) {
        // A lost device: destruction proceeds regardless.
    }
    graph_.reset();
}

void FrameRenderer::wait_idle() {
    loop_->wait_idle();
}

void FrameRenderer::set_submit_hooks(std::function<void(VkCommandBuffer)> record_after,
                                     engine::FrameSubmitSync sync) {
    record_after_ = std::move(record_after);
    sync_ = sync;
}

void FrameRenderer::ensure_scalar(std::span<const float> scalar) {
    if (scalar_ && scalar_values_.size() == scalar.size() &&
        std::equal(scalar.begin(), scalar.end(), scalar_values_.begin())) {
        return;
    }
    // Frames in flight may still read the old buffer: it goes once they have finished.
    if (scalar_) {
        auto old = std::make_shared<engine::Buffer>(std::move(scalar_));
        loop_->defer([old]() mutable { old.reset(); });
    }
    scalar_ = passes::upload_vertex_scalar(context_, scalar);
    scalar_values_.assign(scalar.begin(), scalar.end());
}

void FrameRenderer::ensure_texture(const std::filesystem::path& path) {
    if (texture_path_ && *texture_path_ == path) {
        return;
    }
    // The default: the embedded brick texture (assets/README.md).
    const engine::Rgba8Image tex =
        path.empty() ? engine::decode_png_rgba(assets::embedded_file("textures/brick.png"),
                                               "textures/brick.png")
                     : engine::read_png_rgba(path);
    kernels_.composite.set_texture(tex.width, tex.height, tex.pixels); // waits for the device
    texture_path_ = path;
}

std::uint64_t FrameRenderer::submit_shaded(const engine::GpuMesh& mesh, const FrameOptions& options,
                                           const FrameTarget* target) {
    auto pending = std::make_unique<Pending>();
    pending->start = Clock::now();
    if (options.width == 0 || options.height == 0) {
        throw engine::Error("frame size must be non-zero");
    }
    FrameView view;
    view.extent = {options.width, options.height};
    view.camera = engine::orbit_camera(options.camera, mesh.bounds(),
                                       float(options.width) / float(options.height));
    pending->camera = view.camera;
    engine::FrameSlot& slot = loop_->begin();
    graph_->reset();
    const engine::ImageHandle colour =
        add_shaded_frame(*graph_, kernels_, mesh, view, options.shade);
    return finish_submit(options, target, colour, slot, std::move(pending));
}

std::uint64_t FrameRenderer::submit_styled(const engine::GpuMesh& mesh,
                                           std::span<const float> scalar,
                                           const FrameOptions& options, const StyleSettings& style,
                                           const FrameTarget* target,
                                           const std::filesystem::path& dump) {
    auto pending = std::make_unique<Pending>();
    pending->start = Clock::now();
    if (options.width == 0 || options.height == 0) {
        throw engine::Error("frame size must be non-zero");
    }
    if (scalar.size() != mesh.vertex_count()) {
        throw engine::Error("the scalar needs one value per vertex");
    }
    ensure_texture(style.texture);
    ensure_scalar(scalar);
    FrameView view;
    view.extent = {options.width, options.height};
    view.camera = engine::orbit_camera(options.camera, mesh.bounds(),
                                       float(options.width) / float(options.height));
    pending->camera = view.camera;
    FrameScene scene;
    scene.mesh = &mesh;
    scene.scalar = scalar_.handle();
    scene.scalar_bytes = scalar_.size();
    const auto [smin, smax] = std::minmax_element(scalar.begin(), scalar.end());
    scene.scalar_min = *smin;
    scene.scalar_max = *smax;
    scene.vessel_radius =
        options.vessel_radius > 0.0 ? options.vessel_radius : measure(mesh).radius;
    ResolvedStyle resolved;
    try {
        resolved = resolve_style(style, scene, view);
    } catch (const std::invalid_argument& e) {
        throw engine::Error(e.what());
    }
    engine::FrameSlot& slot = loop_->begin();
    graph_->reset();
    std::optional<CoherentVFrame> coherent;
    if (style.v_mode == VMode::coherent) {
        if (!history_) {
            history_ = std::make_unique<VHistory>(context_);
        }
        coherent = history_->begin_frame(*graph_, view.camera, view.extent, style.v_blend,
                                         float(kHistoryDepthRadii * scene.vessel_radius));
        view.coherent = &*coherent;
    } else if (history_) {
        history_->reset(); // back to coherent later: start afresh
    }
    try {
        const FrameOutputs out = add_illustrative_frame(*graph_, kernels_, scene, view, resolved);
        if (!dump.empty() || options.surface_sample) {
            pending->dump = add_frame_dump(context_, *graph_, out, scene, view, resolved);
            pending->dump_dir = dump;
            pending->surface = options.surface_sample;
        }
        return finish_submit(options, target, out.colour, slot, std::move(pending));
    } catch (...) {
        if (coherent) {
            history_->reset(); // the history this frame was to write was never written
        }
        throw;
    }
}

std::uint64_t FrameRenderer::finish_submit(const FrameOptions& options, const FrameTarget* target,
                                           engine::ImageHandle colour, engine::FrameSlot& slot,
                                           std::unique_ptr<Pending> pending) {
    pending->width = options.width;
    pending->height = options.height;
    pending->slot = slot.index;
    if (target) {
        if (target->extent.width != options.width || target->extent.height != options.height) {
            throw engine::Error("the frame target's size does not match the frame");
        }
        add_present_pass(*graph_, colour, *target);
    } else {
        const VkDeviceSize bytes = VkDeviceSize{options.width} * options.height * 4;
        engine::Buffer& rb = readback_[slot.index];
        if (!rb || rb.size() != bytes) {
            // The slot's previous frame has finished (FrameLoop::begin waited for it).
            rb = engine::Buffer();
            rb = engine::Buffer(context_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                engine::MemoryUsage::Readback);
        }
        add_readback_pass(*graph_, colour, rb);
        pending->readback = true;
    }
    graph_->compile({options.width, options.height});
    graph_->execute(slot.cmd, slot.timestamps.get());
    if (record_after_) {
        record_after_(slot.cmd);
    }
    pending->frame = loop_->submit(slot, sync_);
    pending->cpu_ms = ms_between(pending->start, Clock::now());
    const std::uint64_t frame = pending->frame;
    pending_.push_back(std::move(pending));
    return frame;
}

RenderedFrame FrameRenderer::take(std::uint64_t frame) {
    const auto it = std::find_if(pending_.begin(), pending_.end(),
                                 [&](const auto& p) { return p->frame == frame; });
    if (it == pending_.end()) {
        throw engine::Error("frame " + std::to_string(frame) + " was not submitted or was taken");
    }
    std::unique_ptr<Pending> p = std::move(*it);
    pending_.erase(it);
    loop_->wait(frame);
    RenderedFrame out;
    out.frame = frame;
    out.width = p->width;
    out.height = p->height;
    out.camera = p->camera;
    out.cpu_ms = p->cpu_ms;
    if (p->readback) {
        const std::size_t bytes = std::size_t{p->width} * p->height * 4;
        out.rgba.resize(bytes);
        std::memcpy(out.rgba.data(), readback_[p->slot].mapped(), bytes);
    }
    // The slot's timestamps stay valid until the slot is begun again (kFramesInFlight later).
    const engine::FrameSlot& slot = loop_->slot(p->slot);
    if (slot.frame == frame) {
        out.gpu_timings = slot.timestamps->results();
        out.gpu_ms = slot.timestamps->span_ms();
    }
    if (p->dump && !p->dump_dir.empty()) {
        write_frame_dump(*p->dump, p->dump_dir);
    }
    if (p->dump && p->surface) {
        out.surface = surface_sample(*p->dump);
    }
    out.wall_ms = ms_between(p->start, Clock::now());
    return out;
}

geometry::MeshScale FrameRenderer::measure(const engine::GpuMesh& mesh) {
    const engine::Bounds& b = mesh.bounds();
    MeasuredMesh key;
    key.vertices = mesh.vertex_buffer().handle();
    key.indices = mesh.index_buffer().handle();
    key.vertex_count = mesh.vertex_count();
    key.index_count = mesh.index_count();
    key.min = b.min;
    key.max = b.max;
    if (key.vertices == measured_.vertices && key.indices == measured_.indices &&
        key.vertex_count == measured_.vertex_count && key.index_count == measured_.index_count &&
        key.min == measured_.min && key.max == measured_.max) {
        return measured_.scale;
    }
    constexpr std::uint32_t kFloats = sizeof(engine::MeshVertex) / 4;
    const std::vector<std::uint32_t> vw =
        read_storage_words(context_, key.vertices, key.vertex_count * kFloats);
    const std::vector<std::uint32_t> iw =
        read_storage_words(context_, key.indices, key.index_count);
    Eigen::MatrixX3d V(key.vertex_count, 3);
    for (std::uint32_t v = 0; v < key.vertex_count; ++v) {
        for (int k = 0; k < 3; ++k) {
            float x = 0.0f;
            std::memcpy(&x, &vw[std::size_t(v) * kFloats + k], 4);
            V(v, k) = x;
        }
    }
    Eigen::MatrixX3i F(key.index_count / 3, 3);
    for (std::uint32_t f = 0; f < key.index_count / 3; ++f) {
        for (int k = 0; k < 3; ++k) {
            F(f, k) = int(iw[3 * std::size_t(f) + k]);
        }
    }
    key.scale = geometry::measure_mesh(V, F);
    measured_ = key;
    return key.scale;
}

std::string FrameRenderer::graphviz() const {
    return graph_->to_graphviz();
}

void render_pipelined(FrameRenderer& renderer, int count,
                      const std::function<std::uint64_t(int)>& submit,
                      const std::function<void(int, RenderedFrame&)>& taken,
                      std::size_t max_in_flight) {
    if (max_in_flight < 1 || max_in_flight > engine::kFramesInFlight) {
        throw engine::Error("frames in flight must be 1.." +
                            std::to_string(engine::kFramesInFlight));
    }
    std::vector<std::uint64_t> in_flight;
    std::vector<Clock::time_point> done;
    int next_taken = 0;
    for (int i = 0; i < count; ++i) {
        in_flight.push_back(submit(i));
        while (!in_flight.empty() && (in_flight.size() == max_in_flight || i + 1 == count)) {
            RenderedFrame frame = renderer.take(in_flight.front());
            in_flight.erase(in_flight.begin());
            done.push_back(Clock::now());
            const std::size_t k = done.size() - 1;
            const std::size_t span = std::min(k, max_in_flight);
            if (span > 0) {
                frame.wall_ms = ms_between(done[k - span], done[k]) / double(span);
            }
            taken(next_taken++, frame);
        }
    }
}

std::vector<RenderedFrame> render_pipelined(FrameRenderer& renderer, int count,
                                            const std::function<std::uint64_t(int)>& submit,
                                            std::size_t max_in_flight) {
    std::vector<RenderedFrame> out;
    render_pipelined(
        renderer, count, submit,
        [&](int, RenderedFrame& frame) { out.push_back(std::move(frame)); }, max_in_flight);
    return out;
}

void write_frame_png(const std::filesystem::path& path, const RenderedFrame& frame) {
    if (path.has_parent_path()) {
        std::error_code ec;
        std::filesystem::create_directories(path.parent_path(), ec);
        if (ec) {
            throw engine::Error("cannot create directory " + path.parent_path().string() + ": " +
                                ec.message());
        }
    }
    engine::write_png(path, frame.width, frame.height, 4, frame.rgba);
}

} // namespace ramus::frame
