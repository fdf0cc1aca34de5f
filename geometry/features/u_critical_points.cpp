#include "geometry/features/u_critical_points.h"

#include "geometry/error.h"
#include "geometry/mesh/topology.h"

#include <cmath>
#include <vector>

namespace ramus::geometry {

UCriticalPoints count_critical_points(const Eigen::MatrixX3i& F, const Eigen::VectorXd& f) {
    const Topology topo(F, f.size()); // throws InvalidInput for bad indices
    return count_critical_points(topo, f);
}

UCriticalPoints count_critical_points(const Topology& topo, const Eigen::VectorXd& f) {
    const Eigen::Index n = f.size();
    if (topo.vertex_count() != n) {
        throw InvalidInput("critical points: " + std::to_string(n) + " values for " +
                           std::to_string(topo.vertex_count()) + " vertices");
    }
    UCriticalPoints out;
    // Plateaus: connected sets of equal finite values, flooded over one-ring edges.
    std::vector<int> plateau(static_cast<std::size_t>(n), -1);
    std::vector<int> stack;
    for (Eigen::Index s = 0; s < n; ++s) {
        if (plateau[s] >= 0 || !std::isfinite(f[s]) || topo.one_ring(int(s)).empty()) {
            continue;
        }
        const int id = int(s);
        const double value = f[s];
        bool any_lower = false, any_higher = false;
        plateau[s] = id;
        stack.assign(1, id);
        while (!stack.empty()) {
            const int v = stack.back();
            stack.pop_back();
            for (const int w : topo.one_ring(v)) {
                if (!std::isfinite(f[w])) {
                    continue;
                }
                if (f[w] == value) {
                    if (plateau[w] < 0) {
                        plateau[w] = id;
                        stack.push_back(w);
                    }
                } else {
                    (f[w] < value ? any_lower : any_higher) = true;
                }
            }
        }
        out.minima += any_higher && !any_lower ? 1 : 0;
        out.maxima += any_lower && !any_higher ? 1 : 0;
    }
    // Saddles on closed fans of the perturbed function (ties by index).
    const auto higher = [&](int j, int i) {
        return f[j] > f[i] || (f[j] == f[i] && j > i);
    };
    for (Eigen::Index v = 0; v < n; ++v) {
        const int vi = int(v);
        if (!std::isfinite(f[v]) || !topo.is_manifold_vertex(vi) || topo.is_boundary_vertex(vi)) {
            continue;
        }
        const auto ring = topo.one_ring(vi);
        // A plateau vertex (U's zero on a source set, a flat patch) is no saddle: the index
        // order inside a plateau is arbitrary and made hundreds on a cap's disc.
        bool on_plateau = false;
        for (const int w : ring) {
            on_plateau = on_plateau || f[w] == f[v];
        }
        if (on_plateau) {
            continue;
        }
        int changes = 0;
        for (std::size_t k = 0; k < ring.size(); ++k) {
            changes += higher(ring[k], vi) != higher(ring[(k + 1) % ring.size()], vi) ? 1 : 0;
        }
        out.saddles += changes >= 4 ? 1 : 0;
    }
    return out;
}

} // namespace ramus::geometry
