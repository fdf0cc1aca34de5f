#include "geometry/io/detail/file_bytes.h"

#include "geometry/error.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <system_error>

namespace ramus::geometry::io_detail {

std::string display_name(const std::filesystem::path& path) {
    return path.string();
}

namespace {
struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;
} // namespace

std::string read_file_bytes(const std::filesystem::path& path) {
    const std::string name = display_name(path);
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status)) {
        throw IoError(name + ": no such file");
    }
    if (std::filesystem::is_directory(status)) {
        throw IoError(name + ": is a directory, not a mesh file");
    }
    FilePtr file(std::fopen(path.c_str(), "rb"));
    if (!file) {
        throw IoError(name + ": cannot open (" + std::strerror(errno) + ")");
    }
    std::string bytes;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > 0) {
        bytes.resize(static_cast<std::size_t>(size));
        const std::size_t got = std::fread(bytes.data(), 1, bytes.size(), file.get());
        bytes.resize(got);
    }
    // Pipes and special files report no size: read until the end.
    char buffer[65536];
    std::size_t got = 0;
    while ((got = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) {
        bytes.append(buffer, got);
    }
    if (std::ferror(file.get())) {
        throw IoError(name + ": read error (" + std::strerror(errno) + ")");
    }
    if (bytes.empty()) {
        throw IoError(name + ": file is empty");
    }
    return bytes;
}

void write_file_bytes(const std::filesystem::path& path, const std::string& bytes) {
    const std::string name = display_name(path);
    FilePtr file(std::fopen(path.c_str(), "wb"));
    if (!file) {
        throw IoError(name + ": cannot create (" + std::strerror(errno) + ")");
    }
    if (std::fwrite(bytes.data(), 1, bytes.size(), file.get()) != bytes.size()) {
        throw IoError(name + ": write error (" + std::strerror(errno) + ")");
    }
    if (std::fclose(file.release()) != 0) {
        throw IoError(name + ": write error (" + std::strerror(errno) + ")");
    }
}

} // namespace ramus::geometry::io_detail
