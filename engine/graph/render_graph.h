#pragma once
// RenderGraph: passes declare the images and buffers they read and write (typed, versioned
// handles, Filament-style); compile(frame extent) derives the execution order from the data flow
// (topological, stable w.r.t. declaration order), culls passes whose results nobody uses, plans
// the minimal synchronization2 barriers and layout transitions, and allocates transient resources
// through a GraphBackend (reusing physical resources of identical description whose lifetimes do
// not overlap; resolution-dependent ones are re-created when the extent changes). execute(cmd)
// records, for each pass in order, its barriers and then its callback.
//
// Usage:
//   RenderGraph graph(backend);
//   auto fmt = ImageDesc::frame_relative(VK_FORMAT_R8G8B8A8_UNORM);
//   ImageHandle mask = graph.create_image("mask", fmt);
//   graph.add_pass(
//       "raster", PassKind::Graphics,
//       [&](PassBuilder& b) { mask = b.write(mask, Access::ColorAttachment); },
//       [=](PassContext& ctx) { /* vkCmdBeginRendering with ctx.image_view(mask) */ });
//   graph.compile({1920, 1080});
//   graph.execute(cmd);
//
// Capture rules: setup runs immediately inside add_pass() (capture by reference is fine);
// execute callbacks run at every execute() (capture handles by value). The execute lambda is
// built before setup runs, so handles it captures are the pre-setup versions: lookups accept any
// version of a declared resource, so that works; to hand setup's results (e.g. pp.current())
// to execute, use the add_pass<Data> variant.
//
// Data flow and versions: write(h) returns h with version + 1; the pass producing a version is
// unique. A read of version k depends on its producer (RAW); a write of version k -> k+1 depends
// on the producer of k (WAW; writes may be partial, so the producer of k stays alive) and on every
// reader of k (WAR). Version 0 of a transient is undefined: reading it is a GraphError ("never
// written"); version 0 of an import is the imported content.
//
// Culling: passes that write an imported resource or call side_effect() are roots; a pass is kept
// when a kept pass needs its data (RAW or WAW; a WAR ordering alone keeps nothing). Culled passes
// get no barriers, no physical resources and do not execute.
//
// Aliasing (when the backend supports it): after the identical-description reuse, transient
// images whose lifetimes do not overlap share one memory block (the largest requirement of its
// images); the first use of an image in a block that another image used before also gets a
// global VkMemoryBarrier2 ordering it after that image's accesses.
//
// Barriers (one queue): for each physical resource the planner tracks layout, the last write's
// stages/access and the reads since; it emits an image/buffer barrier for RAW (unless the reader
// stages already see the write), WAW and every layout transition, and a VkMemoryBarrier2 with no
// access bits (execution dependency) for WAR without a layout change. Two reads in the same layout
// need nothing once the write is visible to their stages (a read in a new stage gets its own RAW
// barrier). The first use of a transient in a frame transitions from UNDEFINED with the
// frame's last use of that physical resource as source (the previous frame on the same queue).
// Imported resources start in their ImportedImage/Buffer::initial state; final barriers after the
// last pass put them into their `final` state.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <vulkan/vulkan.h>

#include "engine/graph/graph_access.h"
#include "engine/graph/graph_backend.h"
#include "engine/graph/graph_handles.h"
#include "engine/graph/graph_resources.h"
#include "engine/graph/ping_pong.h"

namespace ramus::engine {

namespace detail {
struct GraphState;
}

/// Declares the accesses of one pass; valid only inside its setup callback. Every method throws
/// GraphError for an invalid/foreign handle, an access impossible for the resource type or pass
/// kind, or a resource declared twice in one pass in conflicting ways (several reads of one
/// resource in the same image layout merge; a read plus a write must use StorageReadWrite).
class PassBuilder {
public:
    /// Reads version h.version. shader_stages overrides the kind's default shader stage (e.g.
    /// VERTEX_SHADER for a vertex-stage texture fetch). Returns h.
    ImageHandle read(ImageHandle h, Access access, VkPipelineStageFlags2 shader_stages = 0);
    BufferHandle read(BufferHandle h, Access access, VkPipelineStageFlags2 shader_stages = 0);
    /// Writes (or reads and writes) version h.version and returns version h.version + 1: use
    /// the returned handle for everything that should see this pass's result.
    [[nodiscard]] ImageHandle write(ImageHandle h, Access access,
                                    VkPipelineStageFlags2 shader_stages = 0);
    [[nodiscard]] BufferHandle write(BufferHandle h, Access access,
                                     VkPipelineStageFlags2 shader_stages = 0);
    /// The pass is never culled (e.g. it writes host-visible memory the graph does not know).
    void side_effect();

private:
    friend class RenderGraph;
    PassBuilder(detail::GraphState& state, std::uint32_t pass) : state_(&state), pass_(pass) {}
    detail::GraphState* state_;
    std::uint32_t pass_;
};

/// What an execute callback sees. Lookups accept any version of a resource the pass declared;
/// others throw GraphError (a pass may only touch what it declared).
class PassContext {
public:
    VkCommandBuffer command_buffer() const noexcept { return cmd_; }
    VkExtent2D frame_extent() const;
    std::string_view pass_name() const;

    VkImage image(ImageHandle h) const;
    VkImageView image_view(ImageHandle h) const;
    VkExtent2D image_extent(ImageHandle h) const;
    VkFormat image_format(ImageHandle h) const;
    /// The layout the graph put the image in for this pass (for VkRenderingAttachmentInfo and
    /// descriptor writes).
    VkImageLayout image_layout(ImageHandle h) const;
    VkBuffer buffer(BufferHandle h) const;
    VkDeviceSize buffer_size(BufferHandle h) const;

private:
    friend class RenderGraph;
    PassContext(const detail::GraphState& state, std::uint32_t pass, VkCommandBuffer cmd)
        : state_(&state), pass_(pass), cmd_(cmd) {}
    const detail::GraphState* state_;
    std::uint32_t pass_;
    VkCommandBuffer cmd_;
};

/// Per-pass hooks around each executed pass (its barriers and its callback), e.g. timestamp
/// queries. order is the pass's position in the execution order (0 .. plan().size() - 1).
class PassTimer {
public:
    virtual ~PassTimer() = default;
    virtual void begin_pass(VkCommandBuffer cmd, std::uint32_t order, std::string_view name) = 0;
    virtual void end_pass(VkCommandBuffer cmd, std::uint32_t order, std::string_view name) = 0;
};

/// One vkCmdPipelineBarrier2 worth of barriers; *_resources name the logical resource each
/// barrier is for (parallel to the barrier arrays; for memory barriers the resource whose
/// hazard it resolves).
struct BarrierBatch {
    std::vector<VkMemoryBarrier2> memory;
    std::vector<std::string> memory_resources;
    std::vector<VkImageMemoryBarrier2> images;
    std::vector<std::string> image_resources;
    std::vector<VkBufferMemoryBarrier2> buffers;
    std::vector<std::string> buffer_resources;

    bool empty() const noexcept { return memory.empty() && images.empty() && buffers.empty(); }
    std::size_t size() const noexcept { return memory.size() + images.size() + buffers.size(); }
};

/// A pass in execution order with the barriers recorded before it.
struct PlannedPass {
    PassId id;
    std::string name;
    PassKind kind = PassKind::Compute;
    BarrierBatch barriers;
};

class RenderGraph {
public:
    explicit RenderGraph(GraphBackend& backend);
    ~RenderGraph(); ///< destroys every physical resource through the backend
    RenderGraph(const RenderGraph&) = delete;
    RenderGraph& operator=(const RenderGraph&) = delete;

    // --- declaration (names must be unique among resources, and among passes) ---------------
    ImageHandle create_image(std::string name, const ImageDesc& desc);
    BufferHandle create_buffer(std::string name, const BufferDesc& desc);
    ImageHandle import_image(std::string name, const ImportedImage& image);
    BufferHandle import_buffer(std::string name, const ImportedBuffer& buffer);
    /// Two transient images "<name>[0]" and "<name>[1]" of one description.
    PingPong create_ping_pong(std::string name, const ImageDesc& desc);

    using SetupFn = std::function<void(PassBuilder&)>;
    using ExecuteFn = std::function<void(PassContext&)>;
    /// Declares a pass; setup runs now. execute may be empty (a pass that only orders work).
    PassId add_pass(std::string name, PassKind kind, const SetupFn& setup, ExecuteFn execute);

    /// Filament-style variant: setup(PassBuilder&, Data&) fills a Data (handles) that execute
    /// receives as const Data&; the returned reference lives as long as the graph's passes.
    template <typename Data, typename Setup, typename Execute>
    const Data& add_pass(std::string name, PassKind kind, Setup&& setup, Execute&& execute) {
        auto data = std::make_shared<Data>();
        add_pass(
            std::move(name), kind, [&](PassBuilder& b) { setup(b, *data); },
            [data, exec = std::forward<Execute>(execute)](PassContext& ctx) {
                exec(ctx, std::as_const(*data));
            });
        return *data;
    }

    /// Replaces an import's VkImage/view (e.g. this frame's swapchain image) without recompiling;
    /// format, extent and states stay as imported.
    void set_imported_image(ImageHandle h, VkImage image, VkImageView view);
    void set_imported_buffer(BufferHandle h, VkBuffer buffer);

    /// Memory aliasing of transient images (on by default; effective only when the backend's
    /// supports_aliasing() is true). Takes effect at the next compile().
    void set_memory_aliasing(bool enabled);
    /// Whether the last compile() placed images in shared memory blocks.
    bool memory_aliasing_active() const;
    /// Number of aliasing memory blocks currently held (0 without aliasing).
    std::size_t memory_block_count() const;

    /// Drops all passes and resources but keeps the physical resources and the compiled plan for
    /// the next compile() (a graph rebuilt every frame reuses them).
    void reset();

    // --- compilation and execution -----------------------------------------------------------
    /// Validates, orders, culls, plans barriers and allocates transients for frame_extent
    /// (non-zero, at most 16384 per side). Throws GraphError for a cycle (naming the passes and
    /// resources), a read of a never-written resource (naming pass and resource) or an invalid
    /// description. When the graph declared since reset() has the same shape as the last compiled
    /// one (resources, descriptions, import states, passes and their accesses, extent; imported
    /// handles and execute callbacks may differ), the compiled plan is reused as it is: a frame
    /// re-declared every frame is compiled once per (size, shape).
    void compile(VkExtent2D frame_extent);
    /// Whether the last compile() reused the previous plan.
    bool plan_reused() const;
    /// How many compile() calls planned from scratch so far.
    std::uint64_t plans_built() const;
    /// Records the compiled frame into cmd. Throws GraphError when not compiled or changed since.
    void execute(VkCommandBuffer cmd, PassTimer* timer = nullptr);

    // --- introspection (after compile) ---------------------------------------------------------
    const std::vector<PlannedPass>& plan() const;
    /// Barriers recorded after the last pass (imports into their final state).
    const BarrierBatch& final_barriers() const;
    bool is_culled(PassId pass) const;
    VkExtent2D frame_extent() const;
    PhysicalImage physical_image(ImageHandle h) const;
    PhysicalBuffer physical_buffer(BufferHandle h) const;
    VkExtent2D image_extent(ImageHandle h) const;
    /// The usage flags the image was (or, for imports, must be) created with.
    VkImageUsageFlags image_usage(ImageHandle h) const;
    /// Number of physical transient images / buffers currently held.
    std::size_t physical_image_count() const;
    std::size_t physical_buffer_count() const;
    /// Device memory of the transients currently held: PhysicalImage/PhysicalBuffer::memory_bytes,
    /// with aliased images counted by their memory blocks' sizes.
    VkDeviceSize transient_memory_bytes() const;

    const std::string& image_name(ImageHandle h) const;
    const std::string& buffer_name(BufferHandle h) const;
    const std::string& pass_name(PassId pass) const;

    /// The graph as Graphviz dot: passes (boxes, culled ones dashed) and resource versions
    /// (ellipses, imports double-bordered) as nodes, edges labelled with the access.
    std::string to_graphviz() const;
    /// A deterministic text listing of the compiled frame: passes in order with their barriers
    /// (stages, accesses, layouts by name) and the physical resource each transient uses.
    std::string describe_plan() const;

private:
    std::unique_ptr<detail::GraphState> state_;
};

} // namespace ramus::engine
