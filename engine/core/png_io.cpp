#include "engine/core/png_io.h"

#include "engine/core/error.h"

#include <climits>
#include <limits>
#include <string>

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

namespace ramus::engine {

void write_png(const std::filesystem::path& path, std::uint32_t width, std::uint32_t height,
               std::uint32_t channels, std::span<const std::uint8_t> pixels) {
    if (width == 0 || height == 0 || channels < 1 || channels > 4) {
        throw Error("invalid PNG dimensions");
    }
    if (pixels.size() != std::size_t{width} * height * channels) {
        throw Error("PNG pixel buffer has the wrong size");
    }
    if (width > INT_MAX / channels || height > INT_MAX) {
        throw Error("PNG too large");
    }
    const int ok = stbi_write_png(path.string().c_str(), static_cast<int>(width),
                                  static_cast<int>(height), static_cast<int>(channels),
                                  pixels.data(), static_cast<int>(width * channels));
    if (!ok) {
        throw Error("cannot write " + path.string());
    }
}

namespace {

// Takes over stb's RGBA pixels (and frees them).
Rgba8Image take_pixels(stbi_uc* data, int w, int h) {
    Rgba8Image image;
    image.width = static_cast<std::uint32_t>(w);
    image.height = static_cast<std::uint32_t>(h);
    image.pixels.assign(data, data + std::size_t(w) * h * 4);
    stbi_image_free(data);
    return image;
}

} // namespace

Rgba8Image read_png_rgba(const std::filesystem::path& path) {
    int w = 0, h = 0, n = 0;
    stbi_uc* data = stbi_load(path.string().c_str(), &w, &h, &n, 4);
    if (!data) {
        throw Error("cannot read image " + path.string());
    }
    return take_pixels(data, w, h);
}

Rgba8Image decode_png_rgba(std::span<const std::uint8_t> bytes, const std::string& what) {
    int w = 0, h = 0, n = 0;
    stbi_uc* data =
        bytes.size() > std::size_t(std::numeric_limits<int>::max())
            ? nullptr
            : stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()), &w, &h, &n, 4);
    if (!data) {
        throw Error("cannot decode image " + what);
    }
    return take_pixels(data, w, h);
}

} // namespace ramus::engine
