#pragma once
// Portable float map (PFM) I/O for one-channel images, as DESIGN.md's `--dump` files use it:
// header "Pf\n<width> <height>\n-1.0\n" (negative scale = little endian), then float32 rows
// bottom row first. In memory the image is row-major top row first (y = 0 at the top).
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace ramus::engine::image {

struct FloatImage {
    int width = 0;
    int height = 0;
    std::vector<float> pixels; ///< row-major, top row first
};

/// Writes a one-channel PFM. comment, if not empty, is written as "# <comment>" lines after the
/// magic (one per line of comment; readers that follow the format skip them, see read_pfm).
/// Throws engine::Error on a size mismatch or I/O failure.
void write_pfm(const std::filesystem::path& path, int width, int height,
               std::span<const float> pixels, const std::string& comment = {});

/// Reads a one-channel ("Pf") PFM of either endianness, skipping '#' comment lines. Throws
/// engine::Error on malformed input or sizes above 32768 per side.
FloatImage read_pfm(const std::filesystem::path& path);

} // namespace ramus::engine::image
