#pragma once
// The triangle mesh every geometry algorithm takes: libigl-style matrices plus named per-vertex
// scalar fields (extra PLY vertex properties, computed fields). Value semantics.
#include <Eigen/Core>
#include <map>
#include <string>

namespace ramus::geometry {

struct Mesh {
    /// #V×3 vertex positions, in the file's own units.
    Eigen::MatrixX3d V;
    /// #F×3 vertex indices per triangle, counter-clockwise seen from outside after cleaning.
    Eigen::MatrixX3i F;
    /// Named per-vertex scalar fields, each of length #V (e.g. "geodesic", "u", extra PLY props).
    std::map<std::string, Eigen::VectorXd> vertex_fields;

    [[nodiscard]] Eigen::Index vertex_count() const { return V.rows(); }
    [[nodiscard]] Eigen::Index face_count() const { return F.rows(); }
};

} // namespace ramus::geometry
