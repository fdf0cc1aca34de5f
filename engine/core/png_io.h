#pragma once
// PNG output and input of 8-bit images through stb_image_write (the implementation is in Debian's
// libstb).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace ramus::engine {

/// Writes width x height pixels of `channels` (1..4) bytes each, rows top first, tightly packed.
/// Throws Error on a size mismatch or when the file cannot be written.
void write_png(const std::filesystem::path& path, std::uint32_t width, std::uint32_t height,
               std::uint32_t channels, std::span<const std::uint8_t> pixels);

/// Reads an 8-bit PNG as RGBA (4 channels). Throws Error when unreadable.
struct Rgba8Image {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<std::uint8_t> pixels; ///< width*height*4, rows top first
};
Rgba8Image read_png_rgba(const std::filesystem::path& path);
/// Decodes PNG bytes in memory (e.g. an embedded asset) as RGBA. `what` names the data in the
/// error. Throws Error when the bytes are not a readable image.
Rgba8Image decode_png_rgba(std::span<const std::uint8_t> bytes, const std::string& what);

} // namespace ramus::engine
