#include "engine/image/pfm.h"

#include "engine/core/error.h"

#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

namespace ramus::engine::image {
namespace {

std::uint32_t byte_swap(std::uint32_t v) {
    return (v >> 24) | ((v >> 8) & 0xff00u) | ((v << 8) & 0xff0000u) | (v << 24);
}

/// Next whitespace-separated header token, skipping '#' comments to the end of their line.
std::string next_token(std::istream& in) {
    std::string tok;
    while (true) {
        const int c = in.get();
        if (c == EOF) {
            return tok;
        }
        if (c == '#' && tok.empty()) {
            std::string skip;
            std::getline(in, skip);
            continue;
        }
        if (c == ' ' || c == '\n' || c == '\r' || c == '\t') {
            if (!tok.empty()) {
                return tok;
            }
            continue;
        }
        tok.push_back(static_cast<char>(c));
    }
}

} // namespace

void write_pfm(const std::filesystem::path& path, int width, int height,
               std::span<const float> pixels, int channels) {
    if (width < 1 || height < 1 || (channels != 1 && channels != 3) ||
        pixels.size() != std::size_t(width) * std::size_t(height) * std::size_t(channels)) {
        throw Error("write_pfm: " + path.string() + ": pixel count does not match " +
                    std::to_string(width) + "x" + std::to_string(height) + "x" +
                    std::to_string(channels));
    }
    std::ofstream out(path, std::ios::binary);
    if (!out) {
        throw Error("cannot write " + path.string());
    }
    out << (channels == 3 ? "PF\n" : "Pf\n") << width << " " << height << "\n-1.0\n";
    const std::size_t row_floats = std::size_t(width) * std::size_t(channels);
    std::vector<std::uint32_t> row(row_floats);
    for (int y = height - 1; y >= 0; --y) {
        std::memcpy(row.data(), pixels.data() + std::size_t(y) * row_floats,
                    sizeof(float) * row_floats);
        if constexpr (std::endian::native == std::endian::big) {
            for (auto& w : row) {
                w = byte_swap(w);
            }
        }
        out.write(reinterpret_cast<const char*>(row.data()),
                  std::streamsize(sizeof(float) * row_floats));
    }
    if (!out) {
        throw Error("write failed: " + path.string());
    }
}

FloatImage read_pfm(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw Error("cannot read " + path.string());
    }
    const std::string magic = next_token(in);
    if (magic != "Pf" && magic != "PF") {
        throw Error(path.string() + ": not a PFM (magic '" + magic + "')");
    }
    FloatImage img;
    img.channels = magic == "PF" ? 3 : 1;
    double scale = 0.0;
    try {
        img.width = std::stoi(next_token(in));
        img.height = std::stoi(next_token(in));
        scale = std::stod(next_token(in)); // the single whitespace after it was consumed
    } catch (const std::exception&) {
        throw Error(path.string() + ": malformed PFM header");
    }
    if (img.width < 1 || img.height < 1 || img.width > 32768 || img.height > 32768 ||
        scale == 0.0) {
        throw Error(path.string() + ": PFM size or scale out of range");
    }
    const bool little = scale < 0.0;
    const bool swap = little != (std::endian::native == std::endian::little);
    const std::size_t row_floats = std::size_t(img.width) * std::size_t(img.channels);
    img.pixels.resize(row_floats * std::size_t(img.height));
    std::vector<std::uint32_t> row(row_floats);
    for (int y = img.height - 1; y >= 0; --y) {
        in.read(reinterpret_cast<char*>(row.data()), std::streamsize(sizeof(float) * row_floats));
        if (!in) {
            throw Error(path.string() + ": PFM data truncated");
        }
        if (swap) {
            for (auto& w : row) {
                w = byte_swap(w);
            }
        }
        std::memcpy(img.pixels.data() + std::size_t(y) * row_floats, row.data(),
                    sizeof(float) * row_floats);
    }
    return img;
}

} // namespace ramus::engine::image
