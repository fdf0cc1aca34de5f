// --scalar NAME|FILE (passes/frame/frame_renderer.h resolve_vertex_scalar): a vertex field, a text
// file with one value per vertex, the documented default, and one-line errors.
#include "engine/core/error.h"
#include "passes/frame/demo_scene.h"
#include "passes/frame/frame_renderer.h"
#include "passes/frame/scene_mesh.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace {

ramus::geometry::Mesh three_vertices() {
    ramus::geometry::Mesh m;
    m.V.resize(3, 3);
    m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0;
    m.F.resize(1, 3);
    m.F << 0, 1, 2;
    return m;
}

} // namespace

TEST(StyleScalar, FieldFileAndDefault) {
    auto m = three_vertices();
    EXPECT_EQ(ramus::frame::resolve_vertex_scalar(m, ""), std::vector<float>(3, 0.0f));
    m.vertex_fields["u"] = Eigen::Vector3d(1, 2, 3);
    EXPECT_EQ(ramus::frame::resolve_vertex_scalar(m, ""), (std::vector<float>{1, 2, 3}));
    m.vertex_fields["geodesic"] = Eigen::Vector3d(4, 5, 6);
    EXPECT_EQ(ramus::frame::resolve_vertex_scalar(m, ""), (std::vector<float>{4, 5, 6}));
    EXPECT_EQ(ramus::frame::resolve_vertex_scalar(m, "u"), (std::vector<float>{1, 2, 3}));
    const auto path = std::filesystem::temp_directory_path() / "ramus_scalar_test.txt";
    std::ofstream(path) << "0.5\n-1\n2e1\n";
    EXPECT_EQ(ramus::frame::resolve_vertex_scalar(m, path.string()),
              (std::vector<float>{0.5f, -1.0f, 20.0f}));
    std::ofstream(path) << "1 2\n";
    EXPECT_THROW(ramus::frame::resolve_vertex_scalar(m, path.string()), ramus::engine::Error);
    std::ofstream(path) << "1 2 3 4\n";
    EXPECT_THROW(ramus::frame::resolve_vertex_scalar(m, path.string()), ramus::engine::Error);
    std::ofstream(path) << "1 x 3\n";
    EXPECT_THROW(ramus::frame::resolve_vertex_scalar(m, path.string()), ramus::engine::Error);
    std::filesystem::remove(path);
    EXPECT_THROW(ramus::frame::resolve_vertex_scalar(m, "/nonexistent/field"),
                 ramus::engine::Error);
}
