#include "tools/app/tree_outputs.h"

namespace ramus::app {

nlohmann::json vessel_tree_json(const geometry::VesselTree& tree) {
    using nlohmann::json;
    json nodes = json::array(), branches = json::array();
    for (std::size_t k = 0; k < tree.nodes.size(); ++k) {
        const geometry::VesselNode& n = tree.nodes[k];
        nodes.push_back({{"id", k},
                         {"kind", geometry::to_string(n.kind)},
                         {"vertex", n.vertex},
                         {"position", {n.position.x(), n.position.y(), n.position.z()}}});
    }
    for (std::size_t b = 0; b < tree.branches.size(); ++b) {
        const geometry::VesselBranch& br = tree.branches[b];
        branches.push_back({{"id", b},
                            {"from", br.from},
                            {"to", br.to},
                            {"length", br.length},
                            {"radius_mean", br.radius_mean},
                            {"radius_min", br.radius_min},
                            {"radius_max", br.radius_max},
                            {"tortuosity", br.tortuosity}});
    }
    return {{"nodes", nodes}, {"branches", branches}};
}

} // namespace ramus::app
