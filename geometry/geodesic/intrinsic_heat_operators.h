#pragma once
// The heat method's cotan Laplacian and lumped mass on the intrinsic Delaunay triangulation of a
// mesh (geometry/operators/intrinsic_delaunay.h), stored in ONE sparsity pattern together with the
// input mesh's Laplacian — the union of both triangulations' edges — so that a single
// fill-reducing ordering serves the heat step, the Poisson step for φ (both intrinsic) and the
// Poisson solve for U (input mesh). Faces no flip touched are the input's faces with the input's
// lengths, so only the changed faces are assembled again: L_i = L + Σ_changed (intrinsic element −
// input element), M_i likewise, kept as sparse changes; the element formulas and the needle guard
// are the operators' (cotan_laplacian.h, mass_matrix.h, triangle_geometry.h).
#include "geometry/operators/intrinsic_delaunay.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <utility>
#include <vector>

namespace ramus::geometry {

/// A face of the intrinsic triangulation that differs from the input face in its slot.
struct IntrinsicFace {
    std::array<int, 3> v{};                           ///< vertices, counter-clockwise
    std::array<int, 3> edge{};                        ///< edge id opposite corner k (in T)
    Eigen::Vector3d weight = Eigen::Vector3d::Zero(); ///< ½ cot of the angle at corner k
    double area = 0.0;                                ///< guarded area
};

struct IntrinsicHeatOperators {
    /// The union pattern (#V×#V, compressed, diagonal stored). Only its structure is meant:
    /// its values are left unset (matrices of this pattern are value arrays of their own).
    Eigen::SparseMatrix<double> pattern;
    /// Slots of the entries of `pattern` that L lacks (the flipped edges' vertex pairs), sorted.
    std::vector<int> extra_slots;
    /// Value slot of each vertex's diagonal entry in `pattern`.
    std::vector<int> diagonal;
    /// L_i − L as (slot in `pattern`, value) terms (a slot may repeat: add them up).
    std::vector<std::pair<int, double>> laplacian_change;
    /// M_i − M as (vertex, value) terms (a vertex may repeat).
    std::vector<std::pair<int, double>> mass_change;
    /// Per face slot: its intrinsic face differs from the input face (then it is in `faces`).
    std::vector<char> face_changed;
    /// The changed faces, in increasing slot order.
    std::vector<IntrinsicFace> faces;

    /// Writes scale·L (L in its own pattern, the one `pattern` was built from) into `out`, a
    /// value array of `pattern` (extra entries 0). One pass over L.
    void scatter(const Eigen::SparseMatrix<double>& L, double scale, double* out) const;
};

/// From positions V (#V×3), faces F (#F×3), the input mesh's cotan Laplacian L (the pattern of
/// CotanLaplacianAssembler for F: values as cotan_laplacian.h) and the intrinsic Delaunay
/// triangulation T of (V, F). O(nnz(L) + #changed faces · log).
IntrinsicHeatOperators intrinsic_heat_operators(const Eigen::MatrixX3d& V,
                                                const Eigen::MatrixX3i& F,
                                                const Eigen::SparseMatrix<double>& L,
                                                const IntrinsicTriangulation& T);

} // namespace ramus::geometry
