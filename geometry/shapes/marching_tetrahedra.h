#pragma once
// Marching tetrahedra on a block-sparse scalar grid (each cube split into the 6 tetrahedra of the
// Kuhn subdivision, which all share the cube's main diagonal, so neighbouring cubes split their
// common faces identically). Surface vertices are shared per grid edge, so the zero level set
// comes out watertight and manifold; a grid value ≥ 0 counts as outside. Triangles are oriented
// with normals pointing towards increasing values (outward for a signed distance).
#include "geometry/mesh/mesh.h"

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace ramus::geometry {

/// Grid values stored per block of `block`³ points. Blocks never sampled carry one sign for all of
/// their points (the caller guarantees the level set does not come within one cell of them).
struct SparseBlockGrid {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    double spacing = 1.0;
    /// Points per axis.
    Eigen::Vector3i dims = Eigen::Vector3i::Zero();
    int block = 8;
    /// Blocks per axis.
    Eigen::Vector3i blocks = Eigen::Vector3i::Zero();
    /// Per block: ≥ 0 slot into `values`; kOutside / kInside for unsampled blocks.
    std::vector<int> state;
    /// block³ values per sampled block, x fastest.
    std::vector<double> values;

    static constexpr int kOutside = -1;
    static constexpr int kInside = -2;

    [[nodiscard]] int block_index(int bx, int by, int bz) const {
        return bx + blocks.x() * (by + blocks.y() * bz);
    }
    [[nodiscard]] double value(int i, int j, int k) const;
    [[nodiscard]] Eigen::Vector3d position(int i, int j, int k) const {
        return origin + spacing * Eigen::Vector3d(i, j, k);
    }
};

/// The zero level set of `grid` as a triangle mesh (V in world units).
[[nodiscard]] Mesh marching_tetrahedra(const SparseBlockGrid& grid);

} // namespace ramus::geometry
