#pragma once
// Whole-file reading for the mesh readers. Every reader works on the bytes in memory, so any size
// a header claims can be checked against the real file size before anything is allocated.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace ramus::geometry::io_detail {

/// The file's name as error messages show it.
std::string display_name(const std::filesystem::path& path);

/// A whole file in memory (uninitialised allocation: no zero-filling of large files).
class FileBytes {
public:
    FileBytes(std::unique_ptr<char[]> data, std::size_t size)
        : data_(std::move(data)), size_(size) {}
    [[nodiscard]] std::string_view view() const { return {data_.get(), size_}; }

private:
    std::unique_ptr<char[]> data_;
    std::size_t size_;
};

/// Throws IoError "<file>: ..." when the file is missing, a directory or empty.
void check_readable(const std::filesystem::path& path);

/// Reads the whole file. Throws IoError "<file>: ..." when it is missing, a directory,
/// unreadable or empty.
FileBytes read_file_bytes(const std::filesystem::path& path);

/// Writes `bytes` to `path` (replacing it). Throws IoError on failure.
void write_file_bytes(const std::filesystem::path& path, const std::string& bytes);

} // namespace ramus::geometry::io_detail
