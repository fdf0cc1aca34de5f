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

void check_readable(const std::filesystem::path& path) {
    const std::string name = display_name(path);
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status)) {
        throw IoError(name + ": no such file");
    }
    if (std::filesystem::is_directory(status)) {
        throw IoError(name + ": is a directory, not a mesh file");
    }
    if (std::filesystem::is_regular_file(status) && std::filesystem::file_size(path, ec) == 0 &&
        !ec) {
        throw IoError(name + ": file is empty");
    }
}

FileBytes read_file_bytes(const std::filesystem::path& path) {
    const std::string name = display_name(path);
    check_readable(path);
    FilePtr file(std::fopen(path.c_str(), "rb"));
    if (!file) {
        throw IoError(name + ": cannot open (" + std::strerror(errno) + ")");
    }
    std::error_code ec;
    const std::uintmax_t size =
        std::filesystem::is_regular_file(path, ec) ? std::filesystem::file_size(path, ec) : 0;
    std::size_t used = 0;
    std::size_t capacity = ec ? 0 : static_cast<std::size_t>(size);
    auto data = std::make_unique_for_overwrite<char[]>(capacity + 1);
    // Read to the end even past the stated size (pipes and special files report none).
    while (true) {
        if (used == capacity) {
            const std::size_t grown = capacity < 65536 ? 65536 : capacity * 2;
            auto bigger = std::make_unique_for_overwrite<char[]>(grown + 1);
            std::memcpy(bigger.get(), data.get(), used);
            data = std::move(bigger);
            capacity = grown;
        }
        const std::size_t got = std::fread(data.get() + used, 1, capacity - used, file.get());
        used += got;
        if (got == 0) {
            break;
        }
    }
    if (std::ferror(file.get())) {
        throw IoError(name + ": read error (" + std::strerror(errno) + ")");
    }
    if (used == 0) {
        throw IoError(name + ": file is empty");
    }
    return FileBytes(std::move(data), used);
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
