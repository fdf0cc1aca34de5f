#pragma once
// Locating ../shared/data (read-only real meshes and reference geodesics). Tests that need it
// call RAMUS_REQUIRE_SHARED_DATA() and are skipped with a message where it is absent.
#include <filesystem>
#include <gtest/gtest.h>

namespace ramus::test {
inline std::filesystem::path shared_dir() {
    return std::filesystem::path(RAMUS_SHARED_DIR);
}
inline std::filesystem::path shared_mesh(const std::string& name) {
    return shared_dir() / "data" / "meshes" / name;
}
inline std::filesystem::path shared_reference(const std::string& name) {
    return shared_dir() / "data" / "reference" / name;
}
inline std::filesystem::path binary_dir() {
    return std::filesystem::path(RAMUS_BINARY_DIR);
}
inline std::filesystem::path source_dir() {
    return std::filesystem::path(RAMUS_SOURCE_DIR);
}
} // namespace ramus::test

#define RAMUS_REQUIRE_SHARED_FILE(path)                                                            \
    do {                                                                                           \
        if (!std::filesystem::exists(path)) {                                                      \
            GTEST_SKIP() << "shared data not present: " << (path);                                 \
        }                                                                                          \
    } while (0)
