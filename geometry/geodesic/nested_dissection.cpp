#include "geometry/geodesic/nested_dissection.h"

#include "geometry/error.h"

#include <algorithm>
#include <array>
#include <camd.h>
#include <limits>
#include <numeric>
#include <string>

namespace ramus::geometry {

FillReducingOrdering nested_dissection_ordering(const Eigen::SparseMatrix<double>& pattern,
                                                const Eigen::MatrixX3d& positions, int leaf_size) {
    const int n = static_cast<int>(pattern.rows());
    if (pattern.rows() != pattern.cols() || !pattern.isCompressed() || positions.rows() != n) {
        throw SolverError("nested dissection needs a square compressed pattern and one position "
                          "per row");
    }
    leaf_size = std::max(leaf_size, 8);
    const int* outer = pattern.outerIndexPtr();
    const int* inner = pattern.innerIndexPtr();

    std::vector<int> vertices(static_cast<size_t>(n));
    std::iota(vertices.begin(), vertices.end(), 0);
    // tag[v] >> 3: the label of the part v is in while that part is cut (labels are never
    // reused, so finished parts never match); kSeparator once v is in a separator.
    constexpr int kSeparator = -1;
    std::vector<int> tag(static_cast<size_t>(n), 0);
    std::vector<double> scratch;
    struct Part {
        int begin, end, depth;
    };
    std::vector<Part> stack{{0, n, 0}};
    std::vector<std::vector<int>> separators; // by depth
    int next_label = 1;
    while (!stack.empty()) {
        const Part part = stack.back();
        stack.pop_back();
        if (part.end - part.begin <= leaf_size) {
            continue;
        }
        int* first = vertices.data() + part.begin;
        int* last = vertices.data() + part.end;
        const int label = next_label++;
        // The median of each axis (a contiguous copy selects ~10× faster than indirect indices).
        Eigen::Vector3d median;
        for (int axis = 0; axis < 3; ++axis) {
            scratch.clear();
            for (const int* v = first; v != last; ++v) {
                scratch.push_back(positions(*v, axis));
            }
            auto mid = scratch.begin() + static_cast<long>(scratch.size() / 2);
            std::nth_element(scratch.begin(), mid, scratch.end());
            median[axis] = *mid;
        }
        // tag[v] = label·8 + bit a set where v is below axis a's median ("x < median"): the
        // crossing test of a neighbour is then one load.
        std::array<long, 3> below{}, below_cut{}, above_cut{};
        for (const int* pv = first; pv != last; ++pv) {
            int code = 0;
            for (int axis = 0; axis < 3; ++axis) {
                const bool is_below = positions(*pv, axis) < median[axis];
                code |= is_below << axis;
                below[axis] += is_below;
            }
            tag[*pv] = label * 8 + code;
        }
        // For each axis, the vertices of either half with a neighbour (in this part) across it.
        for (const int* pv = first; pv != last; ++pv) {
            const int v = *pv;
            const int own = tag[v];
            int crosses = 0;
            for (int k = outer[v]; k < outer[v + 1]; ++k) {
                const int other = tag[inner[k]];
                if ((other >> 3) == label) {
                    crosses |= other ^ own;
                }
            }
            for (int axis = 0; axis < 3; ++axis) {
                if ((crosses >> axis) & 1) {
                    ((own >> axis) & 1 ? below_cut : above_cut)[axis] += 1;
                }
            }
        }
        // The axis with the smallest one-sided separator wins (the widest axis is not enough:
        // an anisotropic grid or a tube cut lengthwise separates with fewer vertices). An axis
        // whose median leaves a half empty (ties) cannot cut.
        const long size = last - first;
        int axis = -1;
        long best = std::numeric_limits<long>::max();
        for (int a = 0; a < 3; ++a) {
            if (below[a] > 0 && below[a] < size && std::min(below_cut[a], above_cut[a]) < best) {
                best = std::min(below_cut[a], above_cut[a]);
                axis = a;
            }
        }
        if (axis < 0) {
            continue; // coincident points: leave the part to CAMD
        }
        const bool cut_below = below_cut[axis] <= above_cut[axis];
        if (static_cast<int>(separators.size()) <= part.depth) {
            separators.resize(static_cast<size_t>(part.depth) + 1);
        }
        const double m = median[axis];
        const int bit = 1 << axis, cut_code = cut_below ? bit : 0;
        for (const int* pv = first; pv != last; ++pv) {
            const int v = *pv;
            if ((tag[v] & bit) != cut_code) {
                continue;
            }
            for (int k = outer[v]; k < outer[v + 1]; ++k) {
                const int other = tag[inner[k]];
                // Only this half's tags change, so the test of its other vertices is unaffected.
                if ((other >> 3) == label && (other & bit) != cut_code) {
                    separators[part.depth].push_back(v);
                    tag[v] = kSeparator;
                    break;
                }
            }
        }
        int* kept_end = std::partition(first, last, [&](int v) { return tag[v] != kSeparator; });
        int* split = std::partition(first, kept_end, [&](int v) { return positions(v, axis) < m; });
        const auto offset = [&](const int* p) {
            return static_cast<int>(p - vertices.data());
        };
        stack.push_back({offset(first), offset(split), part.depth + 1});
        stack.push_back({offset(split), offset(kept_end), part.depth + 1});
    }

    // CAMD constraint sets: the parts' interiors first (set 0), then the separators from the
    // deepest up, so each separator follows everything it separates; CAMD orders by minimum
    // degree within each set.
    std::vector<int> constraint(static_cast<size_t>(n), 0);
    const int levels = static_cast<int>(separators.size());
    for (int depth = 0; depth < levels; ++depth) {
        for (int v : separators[depth]) {
            constraint[v] = levels - depth;
        }
    }
    FillReducingOrdering result;
    result.order.resize(static_cast<size_t>(n));
    double control[CAMD_CONTROL], info[CAMD_INFO];
    camd_defaults(control);
    const int status =
        camd_order(n, outer, inner, result.order.data(), control, info, constraint.data());
    if (status != CAMD_OK && status != CAMD_OK_BUT_JUMBLED) {
        throw SolverError("CAMD ordering failed (status " + std::to_string(status) + ")");
    }
    result.factor_nonzeros = info[CAMD_LNZ];
    result.factor_flops = 2.0 * info[CAMD_NMULTSUBS_LDL] + info[CAMD_LNZ] + n;
    return result;
}

} // namespace ramus::geometry
