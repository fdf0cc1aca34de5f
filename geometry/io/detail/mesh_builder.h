#pragma once
// Growable vertex/triangle lists the readers fill before converting to a Mesh once.
#include "geometry/mesh/mesh.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace ramus::geometry::io_detail {

struct MeshBuilder {
    std::vector<double> positions; // x y z per vertex
    std::vector<int> triangles;    // 3 indices per triangle

    [[nodiscard]] std::int64_t vertex_count() const {
        return static_cast<std::int64_t>(positions.size() / 3);
    }
    void add_vertex(double x, double y, double z) {
        positions.push_back(x);
        positions.push_back(y);
        positions.push_back(z);
    }
    void add_triangle(int a, int b, int c) {
        triangles.push_back(a);
        triangles.push_back(b);
        triangles.push_back(c);
    }
    /// Fan-triangulates polygon (i0, i1, ..., in-1) as (i0, ik, ik+1); fewer than 3 corners
    /// add nothing. Throws InvalidInput "<file>: ..." above kMaxPolygonCorners corners.
    void add_polygon(const int* corners, std::size_t count, std::string_view file) {
        check_polygon_size(count, file);
        for (std::size_t k = 1; k + 1 < count; ++k) {
            add_triangle(corners[0], corners[k], corners[k + 1]);
        }
    }
    static void check_polygon_size(std::size_t count, std::string_view file);
    /// Moves the lists into a Mesh (fields are added by the caller).
    Mesh to_mesh();
};

} // namespace ramus::geometry::io_detail
