#pragma once
// Shared helpers of the io_* and mesh_* tests: a per-test temporary folder and small meshes.
#include "geometry/mesh/mesh.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <unistd.h>

namespace ramus::test {

/// A fresh folder for the running test, removed at the end of the scope.
class TempDir {
public:
    TempDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = std::filesystem::temp_directory_path() /
                ("ramus_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
                 std::to_string(::getpid()));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    [[nodiscard]] std::filesystem::path file(const std::string& name) const { return path_ / name; }
    /// Writes `bytes` verbatim to a file in the folder and returns its path.
    std::filesystem::path write(const std::string& name, const std::string& bytes) const {
        const auto p = file(name);
        std::ofstream(p, std::ios::binary) << bytes;
        return p;
    }

private:
    std::filesystem::path path_;
};

/// Unit octahedron (6 vertices, 8 outward triangles), closed and manifold.
inline geometry::Mesh octahedron() {
    geometry::Mesh m;
    m.V.resize(6, 3);
    m.V << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1;
    m.F.resize(8, 3);
    m.F << 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5;
    return m;
}

} // namespace ramus::test
