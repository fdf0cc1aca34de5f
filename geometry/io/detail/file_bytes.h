#pragma once
// Whole-file reading for the mesh readers. Every reader works on the bytes in memory, so any size
// a header claims can be checked against the real file size before anything is allocated.
#include <cstddef>
#include <filesystem>
#include <string>

namespace ramus::geometry::io_detail {

/// The file's name as error messages show it.
std::string display_name(const std::filesystem::path& path);

/// Reads the whole file. Throws IoError "<file>: ..." when it is missing, a directory,
/// unreadable or empty.
std::string read_file_bytes(const std::filesystem::path& path);

/// Writes `bytes` to `path` (replacing it). Throws IoError on failure.
void write_file_bytes(const std::filesystem::path& path, const std::string& bytes);

} // namespace ramus::geometry::io_detail
