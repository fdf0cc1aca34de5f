// RenderGraph::to_graphviz() and RenderGraph::describe_plan().
#include <set>
#include <sstream>
#include <string>
#include <utility>

#include "engine/graph/graph_state.h"
#include "engine/graph/render_graph.h"
#include "engine/graph/sync_names.h"

namespace ramus::engine {

namespace {

std::string dot_escape(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '"' || c == '\\') {
            out += '\\';
        }
        out += c;
    }
    return out;
}

std::string version_node(std::uint32_t resource, std::uint32_t version) {
    std::string node = "r";
    node += std::to_string(resource);
    node += "_v";
    node += std::to_string(version);
    return node;
}

std::string accesses_label(const detail::AccessDecl& a) {
    std::string label;
    for (Access access : a.accesses) {
        if (!label.empty()) {
            label += ", ";
        }
        label += access_name(access);
    }
    return label;
}

std::string scope(VkPipelineStageFlags2 stages, VkAccessFlags2 access) {
    return stage_flags_name(stages) + " / " + access_flags_name(access);
}

void describe_batch(std::ostringstream& out, const BarrierBatch& batch) {
    for (std::size_t i = 0; i < batch.images.size(); ++i) {
        const VkImageMemoryBarrier2& b = batch.images[i];
        out << "    image " << batch.image_resources[i] << ": ";
        if (b.oldLayout == b.newLayout) {
            out << image_layout_name(b.oldLayout);
        } else {
            out << image_layout_name(b.oldLayout) << " -> " << image_layout_name(b.newLayout);
        }
        out << " | src " << scope(b.srcStageMask, b.srcAccessMask) << " | dst "
            << scope(b.dstStageMask, b.dstAccessMask) << "\n";
    }
    for (std::size_t i = 0; i < batch.buffers.size(); ++i) {
        const VkBufferMemoryBarrier2& b = batch.buffers[i];
        out << "    buffer " << batch.buffer_resources[i] << " | src "
            << scope(b.srcStageMask, b.srcAccessMask) << " | dst "
            << scope(b.dstStageMask, b.dstAccessMask) << "\n";
    }
    for (std::size_t i = 0; i < batch.memory.size(); ++i) {
        const VkMemoryBarrier2& b = batch.memory[i];
        if (b.srcAccessMask == 0 && b.dstAccessMask == 0) {
            out << "    execution " << batch.memory_resources[i] << " | src "
                << stage_flags_name(b.srcStageMask) << " | dst " << stage_flags_name(b.dstStageMask)
                << "\n";
        } else {
            out << "    memory " << batch.memory_resources[i] << " | src "
                << scope(b.srcStageMask, b.srcAccessMask) << " | dst "
                << scope(b.dstStageMask, b.dstAccessMask) << "\n";
        }
    }
}

} // namespace

std::string RenderGraph::to_graphviz() const {
    const detail::GraphState& s = *state_;
    std::ostringstream out;
    out << "digraph render_graph {\n";
    out << "  rankdir=LR;\n";
    out << "  node [fontname=\"Helvetica\", fontsize=10];\n";
    out << "  edge [fontname=\"Helvetica\", fontsize=9];\n";
    std::set<std::pair<std::uint32_t, std::uint32_t>> versions;
    for (const detail::PassDecl& p : s.passes) {
        for (const detail::AccessDecl& a : p.accesses) {
            versions.emplace(a.resource, a.version);
            if (a.write) {
                versions.emplace(a.resource, a.version + 1);
            }
        }
    }
    for (std::uint32_t i = 0; i < s.passes.size(); ++i) {
        const detail::PassDecl& p = s.passes[i];
        const bool culled = s.compiled && i < s.culled.size() && s.culled[i];
        out << "  p" << i << " [shape=box, label=\"" << dot_escape(p.name) << "\\n("
            << pass_kind_name(p.kind) << (culled ? ", culled" : "") << ")\""
            << (culled ? ", style=dashed, color=gray50, fontcolor=gray50" : "") << "];\n";
    }
    for (const auto& [r, v] : versions) {
        const detail::ResourceDecl& d = s.resources[r];
        out << "  " << version_node(r, v) << " [shape=ellipse, label=\"" << dot_escape(d.name)
            << " v" << v << "\"" << (d.imported ? ", peripheries=2" : "")
            << (d.is_image ? "" : ", style=filled, fillcolor=gray90") << "];\n";
    }
    for (std::uint32_t i = 0; i < s.passes.size(); ++i) {
        for (const detail::AccessDecl& a : s.passes[i].accesses) {
            const std::string label = dot_escape(accesses_label(a));
            if (!a.write) {
                out << "  " << version_node(a.resource, a.version) << " -> p" << i << " [label=\""
                    << label << "\"];\n";
                continue;
            }
            if (a.reads_content()) {
                out << "  " << version_node(a.resource, a.version) << " -> p" << i << " [label=\""
                    << label << "\"];\n";
            } else if (a.version > 0) {
                // An overwrite still orders after the previous version.
                out << "  " << version_node(a.resource, a.version) << " -> p" << i
                    << " [style=dotted, arrowhead=empty];\n";
            }
            out << "  p" << i << " -> " << version_node(a.resource, a.version + 1) << " [label=\""
                << label << "\"];\n";
        }
    }
    out << "}\n";
    return out.str();
}

std::string RenderGraph::describe_plan() const {
    const detail::GraphState& s = *state_;
    s.require_compiled();
    std::ostringstream out;
    out << "frame " << s.extent.width << "x" << s.extent.height << "\n";
    out << "resources:\n";
    for (std::uint32_t r = 0; r < s.resources.size(); ++r) {
        const detail::ResourceDecl& d = s.resources[r];
        out << "  " << (d.is_image ? "image " : "buffer ") << d.name << ": ";
        if (d.is_image) {
            out << format_name(d.format()) << " " << s.resource_extent[r].width << "x"
                << s.resource_extent[r].height;
        } else {
            out << s.resource_size[r] << " bytes";
        }
        if (d.imported) {
            out << ", imported";
        } else if (s.resource_slot[r] == kInvalidGraphIndex) {
            out << ", unused";
        } else {
            out << ", physical " << (d.is_image ? "image " : "buffer ") << s.resource_slot[r];
            if (d.is_image && s.image_slots[s.resource_slot[r]].block != kInvalidGraphIndex) {
                out << " in memory block " << s.image_slots[s.resource_slot[r]].block;
            }
        }
        out << "\n";
    }
    if (!s.blocks.empty()) {
        out << "memory blocks:\n";
        for (std::size_t b = 0; b < s.blocks.size(); ++b) {
            out << "  " << b << ": " << s.blocks[b].requirements.size << " bytes, images";
            for (std::uint32_t slot : s.blocks[b].slots) {
                out << " " << slot;
            }
            out << "\n";
        }
    }
    out << "passes:\n";
    for (std::size_t i = 0; i < s.plan.size(); ++i) {
        const PlannedPass& p = s.plan[i];
        out << "  " << i << " " << p.name << " (" << pass_kind_name(p.kind) << ")\n";
        describe_batch(out, p.barriers);
    }
    if (!s.final_barriers.empty()) {
        out << "final:\n";
        describe_batch(out, s.final_barriers);
    }
    std::string culled;
    for (std::uint32_t i = 0; i < s.passes.size(); ++i) {
        if (s.culled[i]) {
            culled += (culled.empty() ? "" : ", ") + s.passes[i].name;
        }
    }
    if (!culled.empty()) {
        out << "culled: " << culled << "\n";
    }
    return out.str();
}

} // namespace ramus::engine
