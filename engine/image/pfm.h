#pragma once
// Portable float map (PFM) I/O, as DESIGN.md's `--dump` files use it: the plain format other
// readers expect (OpenCV, Netpbm, Python): header "Pf\n<width> <height>\n-1.0\n" ("PF" for three
// channels; negative scale = little endian), no comment lines, then float32 rows bottom row
// first, channels interleaved. In memory the image is row-major top row first (y = 0 at the top).
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace ramus::engine::image {

struct FloatImage {
    int width = 0;
    int height = 0;
    int channels = 1;
    std::vector<float> pixels; ///< row-major, top row first, channels interleaved
};

/// Writes a PFM of 1 ("Pf") or 3 ("PF") channels (pixels: width * height * channels). Throws
/// engine::Error on a size mismatch or I/O failure.
void write_pfm(const std::filesystem::path& path, int width, int height,
               std::span<const float> pixels, int channels = 1);

/// Reads a PFM ("Pf" or "PF") of either endianness (tolerating '#' comment lines, which some
/// writers add). Throws engine::Error on malformed input or sizes above 32768 per side.
FloatImage read_pfm(const std::filesystem::path& path);

} // namespace ramus::engine::image
