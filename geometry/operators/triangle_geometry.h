#pragma once
// Per-triangle quantities shared by the discrete operators, with one needle/degeneracy guard so
// that the Laplacian, gradient, divergence and mass matrix agree exactly (L = −Gᵀ·diag(A)·G).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>

namespace ramus::geometry::detail {

/// Floor on a triangle's doubled area relative to its squared edge lengths. Flooring
/// |e1×e2| at 1e-6·(l0²+l1²+l2²) keeps every element stiffness matrix positive semidefinite and
/// finite for needles and zero-area faces (../shared/SOLVERS.md).
inline constexpr double kNeedleFloor = 1e-6;

/// Doubled area |(b−a)×(c−a)| of a triangle, floored by the needle guard (0 only when all three
/// corners coincide).
inline double guarded_double_area(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& c) {
    const Eigen::Vector3d e0 = c - b, e1 = a - c, e2 = b - a;
    const double floor = kNeedleFloor * (e0.squaredNorm() + e1.squaredNorm() + e2.squaredNorm());
    return std::max(e2.cross(-e1).norm(), floor);
}

} // namespace ramus::geometry::detail
