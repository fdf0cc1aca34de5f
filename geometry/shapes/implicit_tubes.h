#pragma once
// The implicit function of a tube tree: per segment the signed distance to its chain of round
// cones (the convex hull of consecutive centre-line spheres), segments combined with a polynomial
// smooth minimum whose width scales with the joining child's radius. Lookups go through a bucket
// grid of cone lists, so one evaluation touches only the few cones that can matter.
#include "geometry/shapes/marching_tetrahedra.h"
#include "geometry/shapes/tube_tree.h"

#include <Eigen/Core>
#include <vector>

namespace ramus::geometry {

class ImplicitTubes {
public:
    /// `segments` validated by the caller. `spacing` is the sampling grid's cell size: the bucket
    /// grid is aligned with it (buckets of `block`³ cells) so grid samples are exactly
    /// reproducible.
    ImplicitTubes(const std::vector<TubeSegment>& segments, double blend, double spacing,
                  int block = 8);

    /// f(p): negative inside, ≈ signed distance near the surface (1-Lipschitz).
    [[nodiscard]] double value(const Eigen::Vector3d& p) const;
    /// Central-difference gradient with step `eps`.
    [[nodiscard]] Eigen::Vector3d gradient(const Eigen::Vector3d& p, double eps) const;
    /// Radius of the nearest tube at the centre-line point nearest to p.
    [[nodiscard]] double local_radius(const Eigen::Vector3d& p) const;

    /// Samples f on the aligned grid (blocks far from the surface left unsampled), values in
    /// (−snap, snap) pushed to ±snap so no surface vertex lands almost on a grid point.
    [[nodiscard]] SparseBlockGrid sample(double snap) const;

    [[nodiscard]] double spacing() const { return spacing_; }

private:
    struct Cone {
        Eigen::Vector3d a;
        Eigen::Vector3d axis; // unit, a → b
        double length;
        double r1;
        double r2;
        double sin_t; // (r1 − r2) / length
        double cos_t;
        int segment;
        Eigen::Vector3d lo;
        Eigen::Vector3d hi;
    };

    [[nodiscard]] double cone_distance(const Cone& c, const Eigen::Vector3d& p) const;
    [[nodiscard]] double value_in_bucket(const Eigen::Vector3d& p, int bucket) const;
    [[nodiscard]] int bucket_of(const Eigen::Vector3d& p) const;

    std::vector<Cone> cones_;
    std::vector<double> segment_blend_; // smooth-min width per segment
    double spacing_;
    int block_;
    double margin_;
    Eigen::Vector3d origin_;
    Eigen::Vector3i dims_;    // grid points per axis
    Eigen::Vector3i buckets_; // buckets per axis
    std::vector<int> bucket_start_;
    std::vector<int> bucket_cones_;
};

} // namespace ramus::geometry
