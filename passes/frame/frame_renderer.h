#pragma once
// Renders frames of a GPU mesh with a render graph on engine::FrameLoop (two frames in flight):
// the shaded frame or the illustrative frame (illustrative_frame.h), either into host memory
// (a per-slot readback buffer) or into an imported target image such as a swapchain image (a GPU
// blit; nothing goes through the host). submit_*() returns as soon as the frame is recorded and
// submitted; take() waits for it and returns its pixels and GPU timings. render_*() is submit +
// take. The graph is declared per frame (its callbacks carry that frame's camera and parameters)
// and keeps its physical resources and its compiled plan across frames: it is planned once per
// (size, style shape, target, dump) and re-executed (engine::RenderGraph::compile).
#include "engine/scene/gpu_mesh.h"
#include "engine/scene/orbit_camera.h"
#include "engine/vulkan/buffer.h"
#include "engine/vulkan/frame_loop.h"
#include "engine/vulkan/graph_backend.h"
#include "engine/vulkan/graph_timestamps.h"
#include "geometry/mesh/mesh_scale.h"
#include "passes/frame/illustrative_frame.h"
#include "passes/frame/style_settings.h"
#include "passes/frame/surface_sample.h"

#include <array>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ramus::frame {

struct FrameOptions {
    std::uint32_t width = 1280;
    std::uint32_t height = 720;
    engine::OrbitCameraSpec camera;
    /// Shading parameters of the shaded frame; the field-of-view tangents and attribute range are
    /// filled in.
    passes::ShadeParams shade;
    /// r̄ (MeshScale::radius) the world-unit style defaults derive from; 0: measured from the GPU
    /// mesh (read back once per mesh).
    double vessel_radius = 0.0;
    /// Styled frames: take() returns the frame's SurfaceSample (depth, V, positions; the
    /// temporal metric's input), read back like a dump.
    bool surface_sample = false;
};

/// An image outside the graph the frame ends in (e.g. the acquired swapchain image): the colour
/// image is blitted into it (format conversion included, e.g. to BGRA8), and the image is left in
/// final_layout for `final_stages` / `final_access`.
struct FrameTarget {
    VkImage image = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkExtent2D extent{0, 0};
    /// The stages a submission's semaphore wait covers (e.g. the swapchain acquire): the blit's
    /// layout transition waits for them.
    VkPipelineStageFlags2 initial_stages = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
    VkImageLayout final_layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    VkPipelineStageFlags2 final_stages = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    VkAccessFlags2 final_access =
        VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
};

struct RenderedFrame {
    std::uint64_t frame = 0; ///< FrameLoop frame number
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<std::uint8_t> rgba; ///< width*height*4 bytes, sRGB, rows top first (empty with a
                                    ///< FrameTarget)
    std::vector<engine::ScopeTiming> gpu_timings; ///< per executed pass
    double gpu_ms = 0.0;                          ///< first pass's start to last pass's end
    double wall_ms = 0.0; ///< submit_*() start to the end of take() (no PNG encoding)
    double cpu_ms = 0.0;  ///< the CPU time submit_*() took (declare, compile, record, submit)
    engine::CameraMatrices camera;
    std::optional<SurfaceSample> surface; ///< with FrameOptions::surface_sample
};

class VHistory;

class FrameRenderer {
public:
    /// The context must outlive the renderer.
    explicit FrameRenderer(engine::Context& context);
    ~FrameRenderer();
    FrameRenderer(const FrameRenderer&) = delete;
    FrameRenderer& operator=(const FrameRenderer&) = delete;

    /// The plain shaded frame (sizes as validated by the CLI; non-zero).
    std::uint64_t submit_shaded(const engine::GpuMesh& mesh, const FrameOptions& options,
                                const FrameTarget* target = nullptr);
    /// The illustrative frame: automatic style keys filled by resolve_style from the mesh, the
    /// scalar (one value per mesh vertex) and the camera; r̄ from options.vessel_radius, else
    /// measure(mesh). dump: if not empty, writes DESIGN.md's intermediate buffers there once the
    /// frame is taken (frame_dump.h).
    std::uint64_t submit_styled(const engine::GpuMesh& mesh, std::span<const float> scalar,
                                const FrameOptions& options, const StyleSettings& style,
                                const FrameTarget* target = nullptr,
                                const std::filesystem::path& dump = {});
    /// Waits for a submitted frame and returns it (each frame once).
    RenderedFrame take(std::uint64_t frame);

    RenderedFrame render(const engine::GpuMesh& mesh, const FrameOptions& options) {
        return take(submit_shaded(mesh, options));
    }
    RenderedFrame render_styled(const engine::GpuMesh& mesh, std::span<const float> scalar,
                                const FrameOptions& options, const StyleSettings& style,
                                const std::filesystem::path& dump = {}) {
        return take(submit_styled(mesh, scalar, options, style, nullptr, dump));
    }

    /// A frame recorded by the caller into the same loop (e.g. the viewer's UI after the frame):
    /// submit_*() with `record_after` set calls it with the command buffer after the frame's
    /// passes and before the submission; `sync` semaphores are added to the submission.
    void set_submit_hooks(std::function<void(VkCommandBuffer)> record_after,
                          engine::FrameSubmitSync sync);

    /// Frames whose graph had to be planned from scratch (the rest reused the compiled plan).
    std::uint64_t plans_built() const { return graph_->plans_built(); }
    /// Graphviz dot of the last submitted frame's graph.
    std::string graphviz() const;
    /// MeshScale of a GPU mesh, read back from its buffers (cached for the last mesh).
    geometry::MeshScale measure(const engine::GpuMesh& mesh);
    engine::FrameLoop& loop() noexcept { return *loop_; }
    FrameKernels& kernels() noexcept { return kernels_; }
    /// Waits for every frame in flight.
    void wait_idle();

private:
    struct Pending;
    std::uint64_t finish_submit(const FrameOptions& options, const FrameTarget* target,
                                engine::ImageHandle colour, engine::FrameSlot& slot,
                                std::unique_ptr<Pending> pending);
    void ensure_scalar(std::span<const float> scalar);
    void ensure_texture(const std::filesystem::path& path);

    engine::Context& context_;
    engine::VulkanGraphBackend backend_;
    FrameKernels kernels_;
    std::unique_ptr<engine::FrameLoop> loop_;
    std::array<engine::Buffer, engine::kFramesInFlight> readback_;
    std::vector<float> scalar_values_;
    engine::Buffer scalar_;
    std::optional<std::filesystem::path> texture_path_;
    struct MeasuredMesh {
        VkBuffer vertices = VK_NULL_HANDLE, indices = VK_NULL_HANDLE;
        std::uint32_t vertex_count = 0, index_count = 0;
        glm::vec3 min{0.0f}, max{0.0f};
        geometry::MeshScale scale;
    } measured_;
    std::function<void(VkCommandBuffer)> record_after_;
    engine::FrameSubmitSync sync_{};
    std::vector<std::unique_ptr<Pending>> pending_;
    std::unique_ptr<VHistory> history_;          // the coherent V's, made on first use
    std::unique_ptr<engine::RenderGraph> graph_; // after backend_: destroyed first
};

/// Renders `count` frames pipelined with up to `max_in_flight` (1..engine::kFramesInFlight) in
/// flight: submit(i) records and submits frame i and returns its frame number; a frame is taken
/// once the next ones are submitted. A frame's wall_ms becomes its completion interval (averaged
/// over the frames in flight: the waiting thread may wake late for one frame and early for the
/// next), i.e. the frame time of a continuous renderer; the first frame keeps its own.
std::vector<RenderedFrame> render_pipelined(FrameRenderer& renderer, int count,
                                            const std::function<std::uint64_t(int)>& submit,
                                            std::size_t max_in_flight = engine::kFramesInFlight);
/// The same, handing each frame to `taken` (its index, in order) as soon as it is taken instead of
/// keeping them: a long sequence need not fit in memory.
void render_pipelined(FrameRenderer& renderer, int count,
                      const std::function<std::uint64_t(int)>& submit,
                      const std::function<void(int, RenderedFrame&)>& taken,
                      std::size_t max_in_flight = engine::kFramesInFlight);

/// Writes a rendered frame as PNG (creating the parent directory), throws engine::Error.
void write_frame_png(const std::filesystem::path& path, const RenderedFrame& frame);

} // namespace ramus::frame
