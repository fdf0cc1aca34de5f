#pragma once
// Internal to the render graph: declarations and the compiled frame, shared by
// render_graph.cpp (declaration, compile, execute) and graph_dump.cpp (graphviz, plan listing).
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "engine/graph/render_graph.h"

namespace ramus::engine::detail {

struct ResourceDecl {
    std::string name;
    bool is_image = true;
    bool imported = false;
    ImageDesc image;   ///< transient image
    BufferDesc buffer; ///< transient buffer
    ImportedImage imported_image;
    ImportedBuffer imported_buffer;

    VkFormat format() const { return imported ? imported_image.format : image.format; }
};

/// One pass's (merged) use of one resource.
struct AccessDecl {
    std::uint32_t resource = kInvalidGraphIndex;
    std::uint32_t version = 0; ///< version read (writes produce version + 1)
    bool write = false;
    std::vector<Access> accesses; ///< as declared (several reads of one resource merge)
    AccessInfo info;

    /// Whether the pass needs the version's content (not a pure overwrite).
    bool reads_content() const { return !write || accesses.front() == Access::StorageReadWrite; }
};

struct PassDecl {
    std::string name;
    PassKind kind = PassKind::Compute;
    RenderGraph::ExecuteFn execute;
    std::vector<AccessDecl> accesses;
    bool side_effect = false;

    const AccessDecl* find(std::uint32_t resource) const {
        for (const AccessDecl& a : accesses) {
            if (a.resource == resource) {
                return &a;
            }
        }
        return nullptr;
    }
};

struct ImageSlot {
    PhysicalImageDesc desc;
    PhysicalImage image;
    std::uint32_t block = kInvalidGraphIndex; ///< aliasing memory block, or none (own memory)
    bool resolution_dependent = false;
};

/// Memory shared by aliased image slots (created at offset 0).
struct MemoryBlock {
    GraphMemory memory;
    VkMemoryRequirements requirements{};
    std::vector<std::uint32_t> slots; ///< indices into GraphState::image_slots
    bool resolution_dependent = false;
};

struct BufferSlot {
    PhysicalBufferDesc desc;
    PhysicalBuffer buffer;
    bool resolution_dependent = false;
};

/// The resource index behind each barrier of a batch (so imports can change handles).
struct BatchResources {
    std::vector<std::uint32_t> images;
    std::vector<std::uint32_t> buffers;
};

/// A compiled frame kept across reset(): reused by compile() when the next frame's declarations
/// have the same shape (signature).
struct CompiledPlan {
    std::string signature; ///< empty: nothing kept
    VkExtent2D extent{0, 0};
    std::vector<PlannedPass> plan;
    std::vector<BatchResources> plan_resources;
    BarrierBatch final_barriers;
    BatchResources final_resources;
    std::vector<bool> culled;
    std::vector<std::uint32_t> resource_slot;
    std::vector<VkExtent2D> resource_extent;
    std::vector<VkDeviceSize> resource_size;
    std::vector<VkFlags> resource_usage;
};

/// The shape of the declared graph at an extent: every resource (name, kind, description, import
/// states — not the imported handles) and every pass (name, kind, accesses). Equal signatures give
/// the same compiled plan.
std::string graph_signature(const GraphState& state, VkExtent2D extent);
/// Exchanges the compiled-frame fields of the state with a kept plan.
void swap_plan(GraphState& state, CompiledPlan& kept);

struct GraphState {
    GraphBackend* backend = nullptr;
    std::vector<ResourceDecl> resources;
    std::vector<PassDecl> passes;
    std::unordered_map<std::string, std::uint32_t> resource_by_name;
    std::unordered_map<std::string, std::uint32_t> pass_by_name;

    // The compiled frame.
    bool compiled = false;
    VkExtent2D extent{0, 0};
    std::vector<PlannedPass> plan;
    std::vector<BatchResources> plan_resources;
    BarrierBatch final_barriers;
    BatchResources final_resources;
    std::vector<bool> culled;                 ///< per pass
    std::vector<std::uint32_t> resource_slot; ///< per resource: transient slot or invalid
    std::vector<VkExtent2D> resource_extent;  ///< per resource (images)
    std::vector<VkDeviceSize> resource_size;  ///< per resource (buffers)
    std::vector<VkFlags> resource_usage;      ///< per resource: image or buffer usage
    CompiledPlan kept;                        ///< the last compiled plan, across reset()
    bool plan_reused = false;                 ///< the last compile() reused `kept`
    std::uint64_t plans_built = 0;            ///< compile() calls that planned from scratch

    // Physical transients (kept across reset() and compile() while their description matches).
    std::vector<ImageSlot> image_slots;
    std::vector<BufferSlot> buffer_slots;
    std::vector<MemoryBlock> blocks;
    bool aliasing_enabled = true;
    bool aliasing_active = false;

    const ResourceDecl& image_decl(ImageHandle h) const;
    const ResourceDecl& buffer_decl(BufferHandle h) const;
    VkImage vk_image(std::uint32_t resource) const;
    VkImageView vk_image_view(std::uint32_t resource) const;
    VkBuffer vk_buffer(std::uint32_t resource) const;
    void require_compiled() const;
};

} // namespace ramus::engine::detail
