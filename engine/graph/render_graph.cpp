#include "engine/graph/render_graph.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <string>

#include "engine/core/error.h"
#include "engine/graph/barrier_planner.h"
#include "engine/graph/graph_state.h"

namespace ramus::engine {

namespace {

constexpr std::uint32_t kMaxImageSide = 16384;
constexpr VkDeviceSize kMaxBufferBytes = VkDeviceSize{1} << 34; // 16 GiB

std::string quoted(const std::string& name) {
    return "'" + name + "'";
}

void check_name(const std::string& name, const char* what) {
    if (name.empty()) {
        throw GraphError(std::string("render graph ") + what + " name must not be empty");
    }
}

VkExtent2D resolve_extent(const ImageDesc& d, VkExtent2D frame) {
    if (d.size_mode == SizeMode::Absolute) {
        return d.extent;
    }
    const auto side = [](std::uint32_t f, float s) {
        const double v = std::ceil(static_cast<double>(f) * static_cast<double>(s));
        return static_cast<std::uint32_t>(std::max(1.0, std::min(v, 4.0 * kMaxImageSide)));
    };
    return {side(frame.width, d.scale_x), side(frame.height, d.scale_y)};
}

VkImageMemoryBarrier2 make_image_barrier(const detail::SyncBarrier& b, VkImage image,
                                         VkImageAspectFlags aspect, std::uint32_t mips,
                                         std::uint32_t layers) {
    VkImageMemoryBarrier2 out{};
    out.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2;
    out.srcStageMask = b.src_stages;
    out.srcAccessMask = b.src_access;
    out.dstStageMask = b.dst_stages;
    out.dstAccessMask = b.dst_access;
    out.oldLayout = b.old_layout;
    out.newLayout = b.new_layout;
    out.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    out.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    out.image = image;
    out.subresourceRange = {aspect, 0, mips, 0, layers};
    return out;
}

VkBufferMemoryBarrier2 make_buffer_barrier(const detail::SyncBarrier& b, VkBuffer buffer) {
    VkBufferMemoryBarrier2 out{};
    out.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2;
    out.srcStageMask = b.src_stages;
    out.srcAccessMask = b.src_access;
    out.dstStageMask = b.dst_stages;
    out.dstAccessMask = b.dst_access;
    out.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    out.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    out.buffer = buffer;
    out.offset = 0;
    out.size = VK_WHOLE_SIZE;
    return out;
}

VkMemoryBarrier2 make_memory_barrier(const detail::SyncBarrier& b) {
    VkMemoryBarrier2 out{};
    out.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2;
    out.srcStageMask = b.src_stages;
    out.srcAccessMask = b.src_access;
    out.dstStageMask = b.dst_stages;
    out.dstAccessMask = b.dst_access;
    return out;
}

} // namespace

// --- detail::GraphState ----------------------------------------------------------------------

namespace detail {

const ResourceDecl& GraphState::image_decl(ImageHandle h) const {
    if (!h.valid() || h.index >= resources.size() || !resources[h.index].is_image) {
        throw GraphError("invalid render graph image handle");
    }
    return resources[h.index];
}

const ResourceDecl& GraphState::buffer_decl(BufferHandle h) const {
    if (!h.valid() || h.index >= resources.size() || resources[h.index].is_image) {
        throw GraphError("invalid render graph buffer handle");
    }
    return resources[h.index];
}

VkImage GraphState::vk_image(std::uint32_t r) const {
    const ResourceDecl& d = resources[r];
    if (d.imported) {
        if (d.imported_image.image == VK_NULL_HANDLE) {
            throw GraphError("imported image " + quoted(d.name) + " has no VkImage");
        }
        return d.imported_image.image;
    }
    if (r >= resource_slot.size() || resource_slot[r] == kInvalidGraphIndex) {
        throw GraphError("image " + quoted(d.name) +
                         " has no physical image in the compiled frame");
    }
    return image_slots[resource_slot[r]].image.image;
}

VkImageView GraphState::vk_image_view(std::uint32_t r) const {
    const ResourceDecl& d = resources[r];
    if (d.imported) {
        return d.imported_image.view;
    }
    vk_image(r); // throws when absent
    return image_slots[resource_slot[r]].image.view;
}

VkBuffer GraphState::vk_buffer(std::uint32_t r) const {
    const ResourceDecl& d = resources[r];
    if (d.imported) {
        if (d.imported_buffer.buffer == VK_NULL_HANDLE) {
            throw GraphError("imported buffer " + quoted(d.name) + " has no VkBuffer");
        }
        return d.imported_buffer.buffer;
    }
    if (r >= resource_slot.size() || resource_slot[r] == kInvalidGraphIndex) {
        throw GraphError("buffer " + quoted(d.name) +
                         " has no physical buffer in the compiled frame");
    }
    return buffer_slots[resource_slot[r]].buffer.buffer;
}

void GraphState::require_compiled() const {
    if (!compiled) {
        throw GraphError("render graph is not compiled (call compile() after declaring passes)");
    }
}

} // namespace detail

// --- PassBuilder -----------------------------------------------------------------------------

namespace {

std::uint32_t declare(detail::GraphState& s, std::uint32_t pass, std::uint32_t resource,
                      std::uint32_t version, bool is_image, Access access,
                      VkPipelineStageFlags2 stages, bool write) {
    detail::PassDecl& p = s.passes.at(pass);
    if (resource >= s.resources.size() || s.resources[resource].is_image != is_image) {
        throw GraphError("pass " + quoted(p.name) + " uses an invalid " +
                         (is_image ? "image" : "buffer") + " handle");
    }
    const detail::ResourceDecl& r = s.resources[resource];
    const std::string where = "pass " + quoted(p.name) + ", resource " + quoted(r.name) + ": ";
    if (is_write_access(access) != write) {
        throw GraphError(where + std::string(access_name(access)) + " must be declared with " +
                         (write ? "read()" : "write()"));
    }
    const VkFormat format = r.format();
    const bool depth_access =
        access == Access::DepthAttachment || access == Access::DepthAttachmentReadOnly;
    if (is_image && depth_access && !is_depth_format(format)) {
        throw GraphError(where + "depth attachment access needs a depth format");
    }
    if (is_image && access == Access::ColorAttachment && is_depth_format(format)) {
        throw GraphError(where + "colour attachment access needs a colour format");
    }
    AccessInfo info;
    try {
        info = resolve_access(access, p.kind, is_image, stages, has_stencil_component(format));
    } catch (const GraphError& e) {
        throw GraphError(where + e.what());
    }
    for (detail::AccessDecl& a : p.accesses) {
        if (a.resource != resource) {
            continue;
        }
        if (a.write || write) {
            throw GraphError(where + "declared twice; a read and a write of one resource in "
                                     "one pass need Access::StorageReadWrite");
        }
        if (a.version != version) {
            throw GraphError(where + "reads two versions of one resource");
        }
        if (is_image && a.info.layout != info.layout) {
            throw GraphError(where + "reads in two image layouts (" +
                             std::string(access_name(a.accesses.front())) + ", " +
                             std::string(access_name(access)) + ")");
        }
        a.accesses.push_back(access);
        a.info.stages |= info.stages;
        a.info.access |= info.access;
        a.info.image_usage |= info.image_usage;
        a.info.buffer_usage |= info.buffer_usage;
        return version;
    }
    detail::AccessDecl a;
    a.resource = resource;
    a.version = version;
    a.write = write;
    a.accesses.push_back(access);
    a.info = info;
    p.accesses.push_back(std::move(a));
    return write ? version + 1 : version;
}

} // namespace

ImageHandle PassBuilder::read(ImageHandle h, Access access, VkPipelineStageFlags2 shader_stages) {
    declare(*state_, pass_, h.index, h.version, true, access, shader_stages, false);
    return h;
}

BufferHandle PassBuilder::read(BufferHandle h, Access access, VkPipelineStageFlags2 shader_stages) {
    declare(*state_, pass_, h.index, h.version, false, access, shader_stages, false);
    return h;
}

ImageHandle PassBuilder::write(ImageHandle h, Access access, VkPipelineStageFlags2 shader_stages) {
    return {h.index,
            declare(*state_, pass_, h.index, h.version, true, access, shader_stages, true)};
}

BufferHandle PassBuilder::write(BufferHandle h, Access access,
                                VkPipelineStageFlags2 shader_stages) {
    return {h.index,
            declare(*state_, pass_, h.index, h.version, false, access, shader_stages, true)};
}

void PassBuilder::side_effect() {
    state_->passes.at(pass_).side_effect = true;
}

// --- PassContext -----------------------------------------------------------------------------

namespace {

const detail::AccessDecl& declared(const detail::GraphState& s, std::uint32_t pass,
                                   std::uint32_t resource) {
    const detail::PassDecl& p = s.passes.at(pass);
    const detail::AccessDecl* a = p.find(resource);
    if (a == nullptr) {
        throw GraphError("pass " + quoted(p.name) + " uses " +
                         (resource < s.resources.size() ? quoted(s.resources[resource].name)
                                                        : std::string("a resource")) +
                         " that it did not declare");
    }
    return *a;
}

} // namespace

VkExtent2D PassContext::frame_extent() const {
    return state_->extent;
}

std::string_view PassContext::pass_name() const {
    return state_->passes.at(pass_).name;
}

VkImage PassContext::image(ImageHandle h) const {
    state_->image_decl(h);
    declared(*state_, pass_, h.index);
    return state_->vk_image(h.index);
}

VkImageView PassContext::image_view(ImageHandle h) const {
    state_->image_decl(h);
    declared(*state_, pass_, h.index);
    return state_->vk_image_view(h.index);
}

VkExtent2D PassContext::image_extent(ImageHandle h) const {
    state_->image_decl(h);
    declared(*state_, pass_, h.index);
    return state_->resource_extent.at(h.index);
}

VkFormat PassContext::image_format(ImageHandle h) const {
    const detail::ResourceDecl& d = state_->image_decl(h);
    declared(*state_, pass_, h.index);
    return d.format();
}

VkImageLayout PassContext::image_layout(ImageHandle h) const {
    state_->image_decl(h);
    return declared(*state_, pass_, h.index).info.layout;
}

VkBuffer PassContext::buffer(BufferHandle h) const {
    state_->buffer_decl(h);
    declared(*state_, pass_, h.index);
    return state_->vk_buffer(h.index);
}

VkDeviceSize PassContext::buffer_size(BufferHandle h) const {
    state_->buffer_decl(h);
    declared(*state_, pass_, h.index);
    return state_->resource_size.at(h.index);
}

// --- RenderGraph: declaration ------------------------------------------------------------------

RenderGraph::RenderGraph(GraphBackend& backend) : state_(std::make_unique<detail::GraphState>()) {
    state_->backend = &backend;
}

RenderGraph::~RenderGraph() {
    for (const detail::ImageSlot& slot : state_->image_slots) {
        state_->backend->destroy_image(slot.image);
    }
    for (const detail::MemoryBlock& block : state_->blocks) {
        state_->backend->free_memory(block.memory);
    }
    for (const detail::BufferSlot& slot : state_->buffer_slots) {
        state_->backend->destroy_buffer(slot.buffer);
    }
}

void RenderGraph::set_memory_aliasing(bool enabled) {
    state_->aliasing_enabled = enabled;
    state_->compiled = false;
}

bool RenderGraph::memory_aliasing_active() const {
    return state_->aliasing_active;
}

std::size_t RenderGraph::memory_block_count() const {
    return state_->blocks.size();
}

namespace {

std::uint32_t add_resource(detail::GraphState& s, detail::ResourceDecl decl) {
    check_name(decl.name, "resource");
    if (s.resource_by_name.count(decl.name) != 0) {
        throw GraphError("render graph resource " + quoted(decl.name) + " declared twice");
    }
    const auto index = static_cast<std::uint32_t>(s.resources.size());
    s.resource_by_name.emplace(decl.name, index);
    s.resources.push_back(std::move(decl));
    s.compiled = false;
    return index;
}

void check_image_desc(const std::string& name, const ImageDesc& d) {
    const std::string where = "image " + quoted(name) + ": ";
    if (d.format == VK_FORMAT_UNDEFINED) {
        throw GraphError(where + "format is undefined");
    }
    if (d.mip_levels == 0 || d.array_layers == 0 || d.mip_levels > 16 || d.array_layers > 2048) {
        throw GraphError(where + "mip levels must be in 1..16 and array layers in 1..2048");
    }
    if (d.size_mode == SizeMode::Absolute) {
        if (d.extent.width == 0 || d.extent.height == 0 || d.extent.width > kMaxImageSide ||
            d.extent.height > kMaxImageSide) {
            throw GraphError(where + "extent " + std::to_string(d.extent.width) + "x" +
                             std::to_string(d.extent.height) + " is outside 1..16384");
        }
    } else if (!(d.scale_x > 0.0f && d.scale_x <= 16.0f && d.scale_y > 0.0f &&
                 d.scale_y <= 16.0f)) {
        throw GraphError(where + "frame-relative scale must be in (0, 16]");
    }
}

} // namespace

ImageHandle RenderGraph::create_image(std::string name, const ImageDesc& desc) {
    check_image_desc(name, desc);
    detail::ResourceDecl d;
    d.name = std::move(name);
    d.image = desc;
    return {add_resource(*state_, std::move(d)), 0};
}

BufferHandle RenderGraph::create_buffer(std::string name, const BufferDesc& desc) {
    if (desc.size == 0 && desc.bytes_per_pixel == 0) {
        throw GraphError("buffer " + quoted(name) + ": size is zero");
    }
    if (desc.size > kMaxBufferBytes || desc.bytes_per_pixel > 1024) {
        throw GraphError("buffer " + quoted(name) + ": size is absurd");
    }
    detail::ResourceDecl d;
    d.name = std::move(name);
    d.is_image = false;
    d.buffer = desc;
    return {add_resource(*state_, std::move(d)), 0};
}

ImageHandle RenderGraph::import_image(std::string name, const ImportedImage& image) {
    if (image.format == VK_FORMAT_UNDEFINED || image.extent.width == 0 ||
        image.extent.height == 0 || image.mip_levels == 0 || image.array_layers == 0) {
        throw GraphError("imported image " + quoted(name) +
                         ": format, extent, mip levels and layers must be set");
    }
    detail::ResourceDecl d;
    d.name = std::move(name);
    d.imported = true;
    d.imported_image = image;
    return {add_resource(*state_, std::move(d)), 0};
}

BufferHandle RenderGraph::import_buffer(std::string name, const ImportedBuffer& buffer) {
    if (buffer.size == 0) {
        throw GraphError("imported buffer " + quoted(name) + ": size is zero");
    }
    detail::ResourceDecl d;
    d.name = std::move(name);
    d.is_image = false;
    d.imported = true;
    d.imported_buffer = buffer;
    return {add_resource(*state_, std::move(d)), 0};
}

PingPong RenderGraph::create_ping_pong(std::string name, const ImageDesc& desc) {
    PingPong pp;
    pp.images[0] = create_image(name + "[0]", desc);
    pp.images[1] = create_image(name + "[1]", desc);
    return pp;
}

PassId RenderGraph::add_pass(std::string name, PassKind kind, const SetupFn& setup,
                             ExecuteFn execute) {
    detail::GraphState& s = *state_;
    check_name(name, "pass");
    if (s.pass_by_name.count(name) != 0) {
        throw GraphError("render graph pass " + quoted(name) + " declared twice");
    }
    const auto index = static_cast<std::uint32_t>(s.passes.size());
    detail::PassDecl p;
    p.name = name;
    p.kind = kind;
    p.execute = std::move(execute);
    s.passes.push_back(std::move(p));
    s.compiled = false;
    try {
        PassBuilder builder(s, index);
        if (setup) {
            setup(builder);
        }
    } catch (...) {
        s.passes.pop_back(); // a failed declaration leaves the graph as it was
        throw;
    }
    s.pass_by_name.emplace(std::move(name), index);
    return {index};
}

void RenderGraph::set_imported_image(ImageHandle h, VkImage image, VkImageView view) {
    const detail::ResourceDecl& d = state_->image_decl(h);
    if (!d.imported) {
        throw GraphError("image " + quoted(d.name) + " is not imported");
    }
    state_->resources[h.index].imported_image.image = image;
    state_->resources[h.index].imported_image.view = view;
}

void RenderGraph::set_imported_buffer(BufferHandle h, VkBuffer buffer) {
    const detail::ResourceDecl& d = state_->buffer_decl(h);
    if (!d.imported) {
        throw GraphError("buffer " + quoted(d.name) + " is not imported");
    }
    state_->resources[h.index].imported_buffer.buffer = buffer;
}

void RenderGraph::reset() {
    detail::GraphState& s = *state_;
    // Keep the compiled plan: the next frame usually declares the same graph again.
    if (s.compiled) {
        s.kept = {};
        s.kept.signature = detail::graph_signature(s, s.extent);
        detail::swap_plan(s, s.kept);
    }
    s.resources.clear();
    s.passes.clear();
    s.resource_by_name.clear();
    s.pass_by_name.clear();
    s.compiled = false;
    s.plan.clear();
    s.plan_resources.clear();
    s.final_barriers = {};
    s.final_resources = {};
    s.culled.clear();
    s.resource_slot.clear();
    s.resource_extent.clear();
    s.resource_size.clear();
    s.resource_usage.clear();
}

// --- RenderGraph: compile ----------------------------------------------------------------------

namespace {

struct Edge {
    std::uint32_t from;
    std::uint32_t to;
    std::uint32_t resource;
    bool data; ///< the consumer needs the producer's result (false: write-after-read order)
};

[[noreturn]] void report_cycle(const detail::GraphState& s, const std::vector<Edge>& edges,
                               const std::vector<bool>& done) {
    // Every pass left over has a predecessor that is left over too: walk predecessors until a
    // pass repeats; the walk from that pass's first visit is the cycle (reversed).
    std::uint32_t start = 0;
    while (done[start]) {
        ++start;
    }
    std::vector<std::uint32_t> walk{start};
    std::vector<const Edge*> via;
    std::vector<int> seen(s.passes.size(), -1);
    seen[start] = 0;
    std::uint32_t u = start;
    for (;;) {
        const Edge* in = nullptr;
        for (const Edge& e : edges) {
            if (e.to == u && !done[e.from]) {
                in = &e;
                break;
            }
        }
        u = in->from;
        via.push_back(in);
        if (seen[u] >= 0) {
            break;
        }
        seen[u] = static_cast<int>(walk.size());
        walk.push_back(u);
    }
    // walk[seen[u]] == u ... walk.back() -> (via) u; forward order is the reverse.
    const auto first = static_cast<std::size_t>(seen[u]);
    std::string msg = "render graph dependency cycle: " + quoted(s.passes[u].name);
    for (std::size_t i = via.size(); i-- > first;) {
        const Edge* e = via[i];
        msg += " -> " + quoted(s.passes[e->to].name) + " (via " +
               quoted(s.resources[e->resource].name) + ")";
    }
    throw GraphError(msg);
}

} // namespace

void RenderGraph::compile(VkExtent2D frame) {
    detail::GraphState& s = *state_;
    s.compiled = false;
    s.plan_reused = false;
    if (frame.width == 0 || frame.height == 0 || frame.width > kMaxImageSide ||
        frame.height > kMaxImageSide) {
        throw GraphError("render graph frame extent " + std::to_string(frame.width) + "x" +
                         std::to_string(frame.height) + " is outside 1..16384");
    }
    // The same shape as the kept plan: reuse it (ordering, culling, barriers and physical
    // resources depend on nothing else; imported handles are read when recording).
    if (!s.kept.signature.empty() && s.kept.signature == detail::graph_signature(s, frame)) {
        detail::swap_plan(s, s.kept);
        s.kept = {};
        s.plan_reused = true;
        s.compiled = true;
        return;
    }
    s.kept = {};
    ++s.plans_built;
    const auto pass_count = static_cast<std::uint32_t>(s.passes.size());
    const auto resource_count = static_cast<std::uint32_t>(s.resources.size());

    // 1. Producer and readers of every resource version.
    std::vector<std::vector<std::uint32_t>> producer(resource_count);
    std::vector<std::vector<std::vector<std::uint32_t>>> readers(resource_count);
    for (std::uint32_t p = 0; p < pass_count; ++p) {
        for (const detail::AccessDecl& a : s.passes[p].accesses) {
            auto& prod = producer[a.resource];
            auto& reads = readers[a.resource];
            const std::uint32_t needed = a.version + (a.write ? 2 : 1);
            if (prod.size() < needed) {
                prod.resize(needed, kInvalidGraphIndex);
                reads.resize(needed);
            }
            if (a.write) {
                std::uint32_t& slot = prod[a.version + 1];
                if (slot != kInvalidGraphIndex) {
                    throw GraphError("passes " + quoted(s.passes[slot].name) + " and " +
                                     quoted(s.passes[p].name) + " both write version " +
                                     std::to_string(a.version + 1) + " of " +
                                     quoted(s.resources[a.resource].name) +
                                     " (use the handle that write() returned)");
                }
                slot = p;
            } else {
                reads[a.version].push_back(p);
            }
        }
    }
    for (std::uint32_t p = 0; p < pass_count; ++p) {
        for (const detail::AccessDecl& a : s.passes[p].accesses) {
            const detail::ResourceDecl& r = s.resources[a.resource];
            if (a.version > 0 && producer[a.resource][a.version] == kInvalidGraphIndex) {
                throw GraphError("pass " + quoted(s.passes[p].name) + " uses version " +
                                 std::to_string(a.version) + " of " + quoted(r.name) +
                                 ", which no pass writes");
            }
            if (a.version == 0 && !r.imported && a.reads_content()) {
                throw GraphError("pass " + quoted(s.passes[p].name) + " reads " + quoted(r.name) +
                                 ", which is never written");
            }
        }
    }

    // 2. Dependencies: RAW and WAW (data), WAR (order only).
    std::vector<Edge> edges;
    for (std::uint32_t p = 0; p < pass_count; ++p) {
        for (const detail::AccessDecl& a : s.passes[p].accesses) {
            if (a.version > 0) {
                const std::uint32_t q = producer[a.resource][a.version];
                if (q != p) {
                    edges.push_back({q, p, a.resource, true});
                }
            }
            if (a.write) {
                for (std::uint32_t q : readers[a.resource][a.version]) {
                    if (q != p) {
                        edges.push_back({q, p, a.resource, false});
                    }
                }
            }
        }
    }

    // 3. Topological order, the earliest-declared ready pass first.
    std::vector<std::uint32_t> indegree(pass_count, 0);
    std::vector<std::vector<std::uint32_t>> successors(pass_count);
    for (const Edge& e : edges) {
        ++indegree[e.to];
        successors[e.from].push_back(e.to);
    }
    std::priority_queue<std::uint32_t, std::vector<std::uint32_t>, std::greater<>> ready;
    for (std::uint32_t p = 0; p < pass_count; ++p) {
        if (indegree[p] == 0) {
            ready.push(p);
        }
    }
    std::vector<std::uint32_t> topo;
    std::vector<bool> done(pass_count, false);
    while (!ready.empty()) {
        const std::uint32_t p = ready.top();
        ready.pop();
        topo.push_back(p);
        done[p] = true;
        for (std::uint32_t q : successors[p]) {
            if (--indegree[q] == 0) {
                ready.push(q);
            }
        }
    }
    if (topo.size() != pass_count) {
        report_cycle(s, edges, done);
    }

    // 4. Culling: keep roots and whatever kept passes need the data of.
    std::vector<bool> kept(pass_count, false);
    std::vector<std::uint32_t> stack;
    for (std::uint32_t p = 0; p < pass_count; ++p) {
        bool root = s.passes[p].side_effect;
        for (const detail::AccessDecl& a : s.passes[p].accesses) {
            root = root || (a.write && s.resources[a.resource].imported);
        }
        if (root) {
            kept[p] = true;
            stack.push_back(p);
        }
    }
    std::vector<std::vector<std::uint32_t>> data_preds(pass_count);
    for (const Edge& e : edges) {
        if (e.data) {
            data_preds[e.to].push_back(e.from);
        }
    }
    while (!stack.empty()) {
        const std::uint32_t p = stack.back();
        stack.pop_back();
        for (std::uint32_t q : data_preds[p]) {
            if (!kept[q]) {
                kept[q] = true;
                stack.push_back(q);
            }
        }
    }
    std::vector<std::uint32_t> order;
    for (std::uint32_t p : topo) {
        if (kept[p]) {
            order.push_back(p);
        }
    }

    // 5. Lifetimes, usage and sizes of the resources the kept passes use.
    std::vector<std::uint32_t> first_use(resource_count, kInvalidGraphIndex);
    std::vector<std::uint32_t> last_use(resource_count, 0);
    std::vector<VkFlags> usage(resource_count, 0);
    for (std::uint32_t i = 0; i < order.size(); ++i) {
        for (const detail::AccessDecl& a : s.passes[order[i]].accesses) {
            first_use[a.resource] = std::min(first_use[a.resource], i);
            last_use[a.resource] = std::max(last_use[a.resource], i);
            usage[a.resource] |=
                s.resources[a.resource].is_image ? a.info.image_usage : a.info.buffer_usage;
        }
    }
    std::vector<VkExtent2D> extents(resource_count, VkExtent2D{0, 0});
    std::vector<VkDeviceSize> sizes(resource_count, 0);
    for (std::uint32_t r = 0; r < resource_count; ++r) {
        const detail::ResourceDecl& d = s.resources[r];
        if (d.is_image) {
            extents[r] = d.imported ? d.imported_image.extent : resolve_extent(d.image, frame);
            if (extents[r].width > kMaxImageSide || extents[r].height > kMaxImageSide) {
                throw GraphError("image " + quoted(d.name) + " would be " +
                                 std::to_string(extents[r].width) + "x" +
                                 std::to_string(extents[r].height) + ", larger than 16384");
            }
            if (!d.imported) {
                usage[r] |= d.image.extra_usage;
            }
        } else {
            sizes[r] = d.imported
                           ? d.imported_buffer.size
                           : d.buffer.size + d.buffer.bytes_per_pixel * frame.width * frame.height;
            if (sizes[r] > kMaxBufferBytes) {
                throw GraphError("buffer " + quoted(d.name) + " would be " +
                                 std::to_string(sizes[r]) + " bytes, more than 16 GiB");
            }
            if (!d.imported) {
                usage[r] |= d.buffer.extra_usage;
            }
        }
    }

    // 6. Physical slots: transients of identical description share one when their lifetimes
    // in the execution order do not overlap.
    struct Slot {
        PhysicalImageDesc image;
        PhysicalBufferDesc buffer;
        std::uint32_t first = 0;
        std::uint32_t last = 0;
        bool resolution_dependent = false;
    };
    std::vector<Slot> image_slots;
    std::vector<Slot> buffer_slots;
    std::vector<std::uint32_t> slot_of(resource_count, kInvalidGraphIndex);
    std::vector<std::uint32_t> transients;
    for (std::uint32_t r = 0; r < resource_count; ++r) {
        if (!s.resources[r].imported && first_use[r] != kInvalidGraphIndex) {
            transients.push_back(r);
        }
    }
    std::stable_sort(transients.begin(), transients.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return first_use[a] < first_use[b]; });
    for (std::uint32_t r : transients) {
        const detail::ResourceDecl& d = s.resources[r];
        const bool resolution_dependent = d.is_image ? d.image.size_mode == SizeMode::FrameRelative
                                                     : d.buffer.bytes_per_pixel != 0;
        std::vector<Slot>& slots = d.is_image ? image_slots : buffer_slots;
        std::uint32_t chosen = kInvalidGraphIndex;
        for (std::uint32_t j = 0; j < slots.size() && chosen == kInvalidGraphIndex; ++j) {
            if (slots[j].last >= first_use[r] ||
                slots[j].resolution_dependent != resolution_dependent) {
                continue;
            }
            const bool same = d.is_image ? (slots[j].image.format == d.image.format &&
                                            slots[j].image.extent.width == extents[r].width &&
                                            slots[j].image.extent.height == extents[r].height &&
                                            slots[j].image.mip_levels == d.image.mip_levels &&
                                            slots[j].image.array_layers == d.image.array_layers)
                                         : slots[j].buffer.size == sizes[r];
            if (same) {
                chosen = j;
            }
        }
        if (chosen == kInvalidGraphIndex) {
            chosen = static_cast<std::uint32_t>(slots.size());
            Slot slot;
            slot.first = first_use[r];
            slot.resolution_dependent = resolution_dependent;
            if (d.is_image) {
                slot.image.format = d.image.format;
                slot.image.extent = extents[r];
                slot.image.mip_levels = d.image.mip_levels;
                slot.image.array_layers = d.image.array_layers;
                slot.image.aspect = format_aspect(d.image.format);
                slot.image.debug_name = d.name;
            } else {
                slot.buffer.size = sizes[r];
                slot.buffer.debug_name = d.name;
            }
            slots.push_back(std::move(slot));
        } else {
            std::string& name =
                d.is_image ? slots[chosen].image.debug_name : slots[chosen].buffer.debug_name;
            name += "+" + d.name;
        }
        slots[chosen].last = last_use[r];
        if (d.is_image) {
            slots[chosen].image.usage |= usage[r];
        } else {
            slots[chosen].buffer.usage |= usage[r];
        }
        slot_of[r] = chosen;
    }

    // 7. Aliasing: image slots whose lifetimes do not overlap share a memory block (same
    // resolution dependence, compatible memory types). Slots are in first-use order.
    const bool aliasing = s.aliasing_enabled && s.backend->supports_aliasing();
    struct PlannedBlock {
        VkMemoryRequirements requirements{};
        std::vector<std::uint32_t> slots;
        std::uint32_t last = 0;
        bool resolution_dependent = false;
    };
    std::vector<PlannedBlock> planned_blocks;
    std::vector<std::uint32_t> block_of(image_slots.size(), kInvalidGraphIndex);
    if (aliasing) {
        for (std::uint32_t j = 0; j < image_slots.size(); ++j) {
            const VkMemoryRequirements req =
                s.backend->image_memory_requirements(image_slots[j].image);
            std::uint32_t chosen = kInvalidGraphIndex;
            for (std::uint32_t b = 0; b < planned_blocks.size() && chosen == kInvalidGraphIndex;
                 ++b) {
                const PlannedBlock& pb = planned_blocks[b];
                if (pb.last < image_slots[j].first &&
                    pb.resolution_dependent == image_slots[j].resolution_dependent &&
                    (pb.requirements.memoryTypeBits & req.memoryTypeBits) != 0) {
                    chosen = b;
                }
            }
            if (chosen == kInvalidGraphIndex) {
                chosen = static_cast<std::uint32_t>(planned_blocks.size());
                PlannedBlock pb;
                pb.requirements = req;
                pb.resolution_dependent = image_slots[j].resolution_dependent;
                planned_blocks.push_back(pb);
            } else {
                VkMemoryRequirements& br = planned_blocks[chosen].requirements;
                br.size = std::max(br.size, req.size);
                br.alignment = std::max(br.alignment, req.alignment);
                br.memoryTypeBits &= req.memoryTypeBits;
            }
            planned_blocks[chosen].slots.push_back(j);
            planned_blocks[chosen].last = image_slots[j].last;
            block_of[j] = chosen;
        }
    }

    // 8. Match the slots (and blocks) with the physical resources held; destroy the rest, create
    // the missing.
    {
        std::vector<detail::ImageSlot> old = std::move(s.image_slots);
        std::vector<detail::MemoryBlock> old_blocks = std::move(s.blocks);
        s.image_slots.clear();
        s.blocks.clear();
        std::vector<bool> taken(old.size(), false);
        std::vector<bool> block_taken(old_blocks.size(), false);
        std::vector<int> match(image_slots.size(), -1);
        std::vector<int> block_match(planned_blocks.size(), -1);
        if (!aliasing) {
            for (std::size_t j = 0; j < image_slots.size(); ++j) {
                for (std::size_t k = 0; k < old.size(); ++k) {
                    if (!taken[k] && old[k].block == kInvalidGraphIndex &&
                        old[k].resolution_dependent == image_slots[j].resolution_dependent &&
                        old[k].desc == image_slots[j].image) {
                        taken[k] = true;
                        match[j] = static_cast<int>(k);
                        break;
                    }
                }
            }
        } else {
            // A block is kept when its requirements and images are exactly the same.
            for (std::size_t b = 0; b < planned_blocks.size(); ++b) {
                const PlannedBlock& pb = planned_blocks[b];
                for (std::size_t k = 0; k < old_blocks.size(); ++k) {
                    const detail::MemoryBlock& ob = old_blocks[k];
                    bool same = !block_taken[k] &&
                                ob.resolution_dependent == pb.resolution_dependent &&
                                ob.requirements.size == pb.requirements.size &&
                                ob.requirements.alignment == pb.requirements.alignment &&
                                ob.requirements.memoryTypeBits == pb.requirements.memoryTypeBits &&
                                ob.slots.size() == pb.slots.size();
                    for (std::size_t i = 0; same && i < pb.slots.size(); ++i) {
                        same = old[ob.slots[i]].desc == image_slots[pb.slots[i]].image;
                    }
                    if (same) {
                        block_taken[k] = true;
                        block_match[b] = static_cast<int>(k);
                        for (std::size_t i = 0; i < pb.slots.size(); ++i) {
                            match[pb.slots[i]] = static_cast<int>(ob.slots[i]);
                            taken[ob.slots[i]] = true;
                        }
                        break;
                    }
                }
            }
        }
        for (std::size_t k = 0; k < old.size(); ++k) {
            if (!taken[k]) {
                s.backend->destroy_image(old[k].image);
            }
        }
        for (std::size_t k = 0; k < old_blocks.size(); ++k) {
            if (!block_taken[k]) {
                s.backend->free_memory(old_blocks[k].memory);
            }
        }
        std::vector<detail::ImageSlot> fresh(image_slots.size());
        std::vector<bool> filled(image_slots.size(), false);
        std::vector<detail::MemoryBlock> fresh_blocks(planned_blocks.size());
        std::vector<bool> block_filled(planned_blocks.size(), false);
        for (std::size_t j = 0; j < image_slots.size(); ++j) {
            if (match[j] >= 0) {
                fresh[j] = old[static_cast<std::size_t>(match[j])];
                fresh[j].desc.debug_name = image_slots[j].image.debug_name;
                fresh[j].block = block_of[j];
                filled[j] = true;
            }
            fresh[j].resolution_dependent = image_slots[j].resolution_dependent;
        }
        for (std::size_t b = 0; b < planned_blocks.size(); ++b) {
            fresh_blocks[b].resolution_dependent = planned_blocks[b].resolution_dependent;
            fresh_blocks[b].requirements = planned_blocks[b].requirements;
            fresh_blocks[b].slots = planned_blocks[b].slots;
            if (block_match[b] >= 0) {
                fresh_blocks[b].memory =
                    old_blocks[static_cast<std::size_t>(block_match[b])].memory;
                block_filled[b] = true;
            }
        }
        try {
            for (std::size_t b = 0; b < planned_blocks.size(); ++b) {
                if (!block_filled[b]) {
                    fresh_blocks[b].memory =
                        s.backend->allocate_memory(planned_blocks[b].requirements);
                    block_filled[b] = true;
                }
            }
            for (std::size_t j = 0; j < image_slots.size(); ++j) {
                if (!filled[j]) {
                    fresh[j].desc = image_slots[j].image;
                    fresh[j].block = block_of[j];
                    fresh[j].image = aliasing
                                         ? s.backend->create_aliased_image(
                                               fresh[j].desc, fresh_blocks[block_of[j]].memory, 0)
                                         : s.backend->create_image(fresh[j].desc);
                    filled[j] = true;
                }
            }
        } catch (...) {
            // Nothing half-made stays behind: free what this compile holds, then report.
            for (std::size_t j = 0; j < fresh.size(); ++j) {
                if (filled[j]) {
                    s.backend->destroy_image(fresh[j].image);
                }
            }
            for (std::size_t b = 0; b < fresh_blocks.size(); ++b) {
                if (block_filled[b]) {
                    s.backend->free_memory(fresh_blocks[b].memory);
                }
            }
            throw;
        }
        s.image_slots = std::move(fresh);
        s.blocks = std::move(fresh_blocks);
        s.aliasing_active = aliasing;
    }
    {
        std::vector<detail::BufferSlot> old = std::move(s.buffer_slots);
        s.buffer_slots.clear();
        std::vector<bool> taken(old.size(), false);
        std::vector<int> match(buffer_slots.size(), -1);
        for (std::size_t j = 0; j < buffer_slots.size(); ++j) {
            for (std::size_t k = 0; k < old.size(); ++k) {
                if (!taken[k] &&
                    old[k].resolution_dependent == buffer_slots[j].resolution_dependent &&
                    old[k].desc == buffer_slots[j].buffer) {
                    taken[k] = true;
                    match[j] = static_cast<int>(k);
                    break;
                }
            }
        }
        for (std::size_t k = 0; k < old.size(); ++k) {
            if (!taken[k]) {
                s.backend->destroy_buffer(old[k].buffer);
            }
        }
        std::vector<detail::BufferSlot> fresh(buffer_slots.size());
        std::vector<bool> filled(buffer_slots.size(), false);
        for (std::size_t j = 0; j < buffer_slots.size(); ++j) {
            if (match[j] >= 0) {
                fresh[j] = old[static_cast<std::size_t>(match[j])];
                fresh[j].desc.debug_name = buffer_slots[j].buffer.debug_name;
                filled[j] = true;
            }
            fresh[j].resolution_dependent = buffer_slots[j].resolution_dependent;
        }
        try {
            for (std::size_t j = 0; j < buffer_slots.size(); ++j) {
                if (!filled[j]) {
                    fresh[j].desc = buffer_slots[j].buffer;
                    fresh[j].buffer = s.backend->create_buffer(fresh[j].desc);
                    filled[j] = true;
                }
            }
        } catch (...) {
            for (std::size_t j = 0; j < fresh.size(); ++j) {
                if (filled[j]) {
                    s.buffer_slots.push_back(fresh[j]);
                }
            }
            throw;
        }
        s.buffer_slots = std::move(fresh);
    }
    s.resource_slot = slot_of;
    s.resource_extent = extents;
    s.resource_size = sizes;
    s.resource_usage = usage;
    s.extent = frame;

    // 9. Barriers. States are per piece of memory: transient image slots (or aliasing blocks)
    // and buffer slots first, then imports. The first run finds each one's state at the end of
    // the frame, which is where the next frame (same queue) starts from; the second run plans
    // with it.
    const std::size_t transient_image_states =
        aliasing ? planned_blocks.size() : image_slots.size();
    const std::size_t image_state_count = transient_image_states + resource_count;
    const std::size_t buffer_state_count = buffer_slots.size() + resource_count;
    const auto state_index = [&](std::uint32_t r) -> std::size_t {
        const bool img = s.resources[r].is_image;
        if (s.resources[r].imported) {
            return (img ? transient_image_states : buffer_slots.size()) + r;
        }
        return img && aliasing ? block_of[slot_of[r]] : slot_of[r];
    };
    // Read runs: consecutive reads of one resource version in one layout (in execution order)
    // share the first one's barrier, whose destination scope covers them all.
    std::vector<std::vector<AccessInfo>> read_scope(order.size());
    {
        std::vector<std::pair<std::uint32_t, std::uint32_t>> open_run(
            resource_count, {kInvalidGraphIndex, 0}); // (order position, access index)
        for (std::uint32_t i = 0; i < order.size(); ++i) {
            const detail::PassDecl& pass = s.passes[order[i]];
            read_scope[i].resize(pass.accesses.size());
            for (std::uint32_t k = 0; k < pass.accesses.size(); ++k) {
                const detail::AccessDecl& a = pass.accesses[k];
                read_scope[i][k] = a.info;
                auto& run = open_run[a.resource];
                if (a.write) {
                    run.first = kInvalidGraphIndex;
                    continue;
                }
                if (run.first != kInvalidGraphIndex) {
                    const detail::AccessDecl& head =
                        s.passes[order[run.first]].accesses[run.second];
                    if (head.version == a.version && head.info.layout == a.info.layout) {
                        AccessInfo& scope = read_scope[run.first][run.second];
                        scope.stages |= a.info.stages;
                        scope.access |= a.info.access;
                        continue;
                    }
                }
                run = {i, k};
            }
        }
    }
    std::vector<detail::SyncState> end_images(transient_image_states);
    std::vector<detail::SyncState> end_buffers(buffer_slots.size());
    std::vector<VkImage> end_last_image(transient_image_states, VK_NULL_HANDLE);
    for (int run = 0; run < 2; ++run) {
        std::vector<detail::SyncState> images(image_state_count);
        std::vector<detail::SyncState> buffers(buffer_state_count);
        // The image that last used each transient image state (aliasing switches images).
        std::vector<VkImage> last_image(image_state_count, VK_NULL_HANDLE);
        if (run == 1) {
            std::copy(end_images.begin(), end_images.end(), images.begin());
            std::copy(end_buffers.begin(), end_buffers.end(), buffers.begin());
            std::copy(end_last_image.begin(), end_last_image.end(), last_image.begin());
        }
        for (std::uint32_t r = 0; r < resource_count; ++r) {
            const detail::ResourceDecl& d = s.resources[r];
            if (d.imported) {
                (d.is_image ? images : buffers)[state_index(r)] = detail::imported_state(
                    d.is_image ? d.imported_image.initial : d.imported_buffer.initial);
            }
        }
        std::vector<bool> seen(resource_count, false);
        std::vector<PlannedPass> plan;
        std::vector<detail::BatchResources> plan_resources;
        for (std::uint32_t pos = 0; pos < order.size(); ++pos) {
            const std::uint32_t p = order[pos];
            const detail::PassDecl& pass = s.passes[p];
            PlannedPass planned;
            planned.id = PassId{p};
            planned.name = pass.name;
            planned.kind = pass.kind;
            detail::BatchResources batch_resources;
            for (std::uint32_t k = 0; k < pass.accesses.size(); ++k) {
                const detail::AccessDecl& a = pass.accesses[k];
                const detail::ResourceDecl& d = s.resources[a.resource];
                const bool discard = !d.imported && !seen[a.resource];
                seen[a.resource] = true;
                const std::size_t si = state_index(a.resource);
                detail::SyncState& st = (d.is_image ? images : buffers)[si];
                BarrierBatch& out = planned.barriers;
                if (d.is_image && !d.imported) {
                    const VkImage image = s.image_slots[slot_of[a.resource]].image.image;
                    const VkPipelineStageFlags2 wait = st.write_stages | st.read_stages;
                    if (discard && last_image[si] != VK_NULL_HANDLE && last_image[si] != image &&
                        wait != 0) {
                        // Another image used this memory: an image barrier covers only its own
                        // image, so a global barrier orders the memory.
                        detail::SyncBarrier alias;
                        alias.src_stages = wait;
                        alias.src_access = st.write_access;
                        alias.dst_stages = a.info.stages;
                        alias.dst_access = a.info.access;
                        out.memory.push_back(make_memory_barrier(alias));
                        out.memory_resources.push_back(d.name);
                    }
                    last_image[si] = image;
                }
                const detail::SyncBarrier b = detail::plan_access(st, a.info, d.is_image, a.write,
                                                                  discard, &read_scope[pos][k]);
                switch (b.kind) {
                case detail::SyncKind::None:
                    break;
                case detail::SyncKind::Execution:
                    out.memory.push_back(make_memory_barrier(b));
                    out.memory_resources.push_back(d.name);
                    break;
                case detail::SyncKind::Image: {
                    const std::uint32_t mips =
                        d.imported ? d.imported_image.mip_levels : d.image.mip_levels;
                    const std::uint32_t layers =
                        d.imported ? d.imported_image.array_layers : d.image.array_layers;
                    const VkImage image = d.imported
                                              ? d.imported_image.image
                                              : s.image_slots[slot_of[a.resource]].image.image;
                    out.images.push_back(
                        make_image_barrier(b, image, format_aspect(d.format()), mips, layers));
                    out.image_resources.push_back(d.name);
                    batch_resources.images.push_back(a.resource);
                    break;
                }
                case detail::SyncKind::Buffer: {
                    const VkBuffer buffer = d.imported
                                                ? d.imported_buffer.buffer
                                                : s.buffer_slots[slot_of[a.resource]].buffer.buffer;
                    out.buffers.push_back(make_buffer_barrier(b, buffer));
                    out.buffer_resources.push_back(d.name);
                    batch_resources.buffers.push_back(a.resource);
                    break;
                }
                }
            }
            plan.push_back(std::move(planned));
            plan_resources.push_back(std::move(batch_resources));
        }
        if (run == 0) {
            std::copy(images.begin(),
                      images.begin() + static_cast<std::ptrdiff_t>(end_images.size()),
                      end_images.begin());
            std::copy(last_image.begin(),
                      last_image.begin() + static_cast<std::ptrdiff_t>(end_last_image.size()),
                      end_last_image.begin());
            std::copy(buffers.begin(),
                      buffers.begin() + static_cast<std::ptrdiff_t>(end_buffers.size()),
                      end_buffers.begin());
            continue;
        }
        BarrierBatch final_batch;
        detail::BatchResources final_resources;
        for (std::uint32_t r = 0; r < resource_count; ++r) {
            const detail::ResourceDecl& d = s.resources[r];
            if (!d.imported) {
                continue;
            }
            detail::SyncState& st = (d.is_image ? images : buffers)[state_index(r)];
            const detail::SyncBarrier b = detail::plan_final(
                st, d.is_image ? d.imported_image.final : d.imported_buffer.final, d.is_image);
            if (b.kind == detail::SyncKind::Image) {
                final_batch.images.push_back(
                    make_image_barrier(b, d.imported_image.image, format_aspect(d.format()),
                                       d.imported_image.mip_levels, d.imported_image.array_layers));
                final_batch.image_resources.push_back(d.name);
                final_resources.images.push_back(r);
            } else if (b.kind == detail::SyncKind::Buffer) {
                final_batch.buffers.push_back(make_buffer_barrier(b, d.imported_buffer.buffer));
                final_batch.buffer_resources.push_back(d.name);
                final_resources.buffers.push_back(r);
            }
        }
        s.plan = std::move(plan);
        s.plan_resources = std::move(plan_resources);
        s.final_barriers = std::move(final_batch);
        s.final_resources = std::move(final_resources);
    }
    s.culled.assign(pass_count, true);
    for (std::uint32_t p : order) {
        s.culled[p] = false;
    }
    s.compiled = true;
}

void detail::swap_plan(GraphState& s, CompiledPlan& k) {
    std::swap(s.extent, k.extent);
    std::swap(s.plan, k.plan);
    std::swap(s.plan_resources, k.plan_resources);
    std::swap(s.final_barriers, k.final_barriers);
    std::swap(s.final_resources, k.final_resources);
    std::swap(s.culled, k.culled);
    std::swap(s.resource_slot, k.resource_slot);
    std::swap(s.resource_extent, k.resource_extent);
    std::swap(s.resource_size, k.resource_size);
    std::swap(s.resource_usage, k.resource_usage);
}

std::string detail::graph_signature(const GraphState& s, VkExtent2D extent) {
    std::string sig;
    const auto put = [&sig](const auto& value) {
        sig.append(reinterpret_cast<const char*>(&value), sizeof(value));
    };
    const auto put_state = [&](const ResourceState& r) {
        put(r.layout);
        put(r.stages);
        put(r.access);
    };
    put(extent.width);
    put(extent.height);
    put(s.aliasing_enabled);
    for (const ResourceDecl& r : s.resources) {
        sig += r.name;
        sig += '\0';
        put(r.is_image);
        put(r.imported);
        if (r.imported && r.is_image) {
            const ImportedImage& i = r.imported_image;
            put(i.format);
            put(i.extent.width);
            put(i.extent.height);
            put(i.mip_levels);
            put(i.array_layers);
            put_state(i.initial);
            put_state(i.final);
        } else if (r.imported) {
            put(r.imported_buffer.size);
            put_state(r.imported_buffer.initial);
            put_state(r.imported_buffer.final);
        } else if (r.is_image) {
            const ImageDesc& d = r.image;
            put(d.format);
            put(d.size_mode);
            put(d.scale_x);
            put(d.scale_y);
            put(d.extent.width);
            put(d.extent.height);
            put(d.mip_levels);
            put(d.array_layers);
            put(d.extra_usage);
        } else {
            put(r.buffer.size);
            put(r.buffer.bytes_per_pixel);
            put(r.buffer.extra_usage);
        }
    }
    for (const PassDecl& p : s.passes) {
        sig += p.name;
        sig += '\0';
        put(p.kind);
        put(p.side_effect);
        put(p.accesses.size());
        for (const AccessDecl& a : p.accesses) {
            put(a.resource);
            put(a.version);
            put(a.write);
            for (Access access : a.accesses) {
                put(access);
            }
            put(a.info.stages);
            put(a.info.access);
            put(a.info.write_access);
            put(a.info.layout);
            put(a.info.image_usage);
            put(a.info.buffer_usage);
        }
    }
    return sig;
}

bool RenderGraph::plan_reused() const {
    return state_->plan_reused;
}

std::uint64_t RenderGraph::plans_built() const {
    return state_->plans_built;
}

// --- RenderGraph: execute ----------------------------------------------------------------------

namespace {

void record_batch(detail::GraphState& s, VkCommandBuffer cmd, BarrierBatch& batch,
                  const detail::BatchResources& resources) {
    if (batch.empty()) {
        return;
    }
    // Imports may have been re-pointed since compile().
    for (std::size_t i = 0; i < batch.images.size(); ++i) {
        batch.images[i].image = s.vk_image(resources.images[i]);
    }
    for (std::size_t i = 0; i < batch.buffers.size(); ++i) {
        batch.buffers[i].buffer = s.vk_buffer(resources.buffers[i]);
    }
    VkDependencyInfo dep{};
    dep.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO;
    dep.memoryBarrierCount = static_cast<std::uint32_t>(batch.memory.size());
    dep.pMemoryBarriers = batch.memory.data();
    dep.bufferMemoryBarrierCount = static_cast<std::uint32_t>(batch.buffers.size());
    dep.pBufferMemoryBarriers = batch.buffers.data();
    dep.imageMemoryBarrierCount = static_cast<std::uint32_t>(batch.images.size());
    dep.pImageMemoryBarriers = batch.images.data();
    s.backend->cmd_pipeline_barrier(cmd, dep);
}

} // namespace

void RenderGraph::execute(VkCommandBuffer cmd, PassTimer* timer) {
    detail::GraphState& s = *state_;
    s.require_compiled();
    for (std::size_t i = 0; i < s.plan.size(); ++i) {
        PlannedPass& planned = s.plan[i];
        const auto order = static_cast<std::uint32_t>(i);
        // The scope opens before the pass's barriers: a pass's time includes waiting for its
        // inputs, so consecutive scopes tile the frame (on lavapipe a dispatch may still run
        // until the next barrier waits for it).
        if (timer != nullptr) {
            timer->begin_pass(cmd, order, planned.name);
        }
        record_batch(s, cmd, planned.barriers, s.plan_resources[i]);
        detail::PassDecl& pass = s.passes[planned.id.index];
        if (pass.execute) {
            PassContext ctx(s, planned.id.index, cmd);
            pass.execute(ctx);
        }
        if (timer != nullptr) {
            timer->end_pass(cmd, order, planned.name);
        }
    }
    record_batch(s, cmd, s.final_barriers, s.final_resources);
}

// --- RenderGraph: introspection ----------------------------------------------------------------

const std::vector<PlannedPass>& RenderGraph::plan() const {
    state_->require_compiled();
    return state_->plan;
}

const BarrierBatch& RenderGraph::final_barriers() const {
    state_->require_compiled();
    return state_->final_barriers;
}

bool RenderGraph::is_culled(PassId pass) const {
    state_->require_compiled();
    if (pass.index >= state_->culled.size()) {
        throw GraphError("invalid render graph pass id");
    }
    return state_->culled[pass.index];
}

VkExtent2D RenderGraph::frame_extent() const {
    state_->require_compiled();
    return state_->extent;
}

PhysicalImage RenderGraph::physical_image(ImageHandle h) const {
    const detail::ResourceDecl& d = state_->image_decl(h);
    if (d.imported) {
        return {d.imported_image.image, d.imported_image.view, 0, 0};
    }
    state_->require_compiled();
    state_->vk_image(h.index); // throws when it has none
    return state_->image_slots[state_->resource_slot[h.index]].image;
}

PhysicalBuffer RenderGraph::physical_buffer(BufferHandle h) const {
    const detail::ResourceDecl& d = state_->buffer_decl(h);
    if (d.imported) {
        return {d.imported_buffer.buffer, 0, 0};
    }
    state_->require_compiled();
    state_->vk_buffer(h.index);
    return state_->buffer_slots[state_->resource_slot[h.index]].buffer;
}

VkExtent2D RenderGraph::image_extent(ImageHandle h) const {
    state_->image_decl(h);
    state_->require_compiled();
    return state_->resource_extent.at(h.index);
}

VkImageUsageFlags RenderGraph::image_usage(ImageHandle h) const {
    const detail::ResourceDecl& d = state_->image_decl(h);
    state_->require_compiled();
    if (!d.imported && state_->resource_slot[h.index] != kInvalidGraphIndex) {
        return state_->image_slots[state_->resource_slot[h.index]].desc.usage;
    }
    return state_->resource_usage.at(h.index);
}

std::size_t RenderGraph::physical_image_count() const {
    return state_->image_slots.size();
}

std::size_t RenderGraph::physical_buffer_count() const {
    return state_->buffer_slots.size();
}

VkDeviceSize RenderGraph::transient_memory_bytes() const {
    VkDeviceSize total = 0;
    for (const detail::ImageSlot& slot : state_->image_slots) {
        total += slot.block == kInvalidGraphIndex ? slot.image.memory_bytes : 0;
    }
    for (const detail::MemoryBlock& block : state_->blocks) {
        total += block.requirements.size;
    }
    for (const detail::BufferSlot& slot : state_->buffer_slots) {
        total += slot.buffer.memory_bytes;
    }
    return total;
}

const std::string& RenderGraph::image_name(ImageHandle h) const {
    return state_->image_decl(h).name;
}

const std::string& RenderGraph::buffer_name(BufferHandle h) const {
    return state_->buffer_decl(h).name;
}

const std::string& RenderGraph::pass_name(PassId pass) const {
    if (pass.index >= state_->passes.size()) {
        throw GraphError("invalid render graph pass id");
    }
    return state_->passes[pass.index].name;
}

} // namespace ramus::engine
