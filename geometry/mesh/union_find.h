#pragma once
// Union-find's find with path halving over a parent array (parent[x] == x at a root), the one
// copy the topology's components, root detection's and U's feature clusters and the vessel
// tree's sweep share.
#include <cstddef>
#include <vector>

namespace ramus::geometry {

inline int find_root(std::vector<int>& parent, int x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
        parent[static_cast<std::size_t>(x)] =
            parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
        x = parent[static_cast<std::size_t>(x)];
    }
    return x;
}

} // namespace ramus::geometry
