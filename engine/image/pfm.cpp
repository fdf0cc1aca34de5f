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
               std::span<const float> pixels, const std::string& comment) {
    if (width < 1 || height < 1 || pixels.size() != std::size_t(width) * std::size_t(height)) {
        throw Error("write_pfm: " + path.string() + ": pixel count does not match " +
                    std::to_string(width) + "x" + std::to_string(height));
    }
    std::ofstream out(path, std::ios::binary);
    if (!out) {
        throw Error("cannot write " + path.string());
    }
    out << "Pf\n";
    if (!comment.empty()) {
        std::istringstream lines(comment);
        std::string line;
        while (std::getline(lines, line)) {
            out << "# " << line << "\n";
        }
    }
    out << width << " " << height << "\n-1.0\n";
    std::vector<std::uint32_t> row(width);
    for (int y = height - 1; y >= 0; --y) {
        std::memcpy(row.data(), pixels.data() + std::size_t(y) * width, sizeof(float) * width);
        if constexpr (std::endian::native == std::endian::big) {
            for (auto& w : row) {
                w = byte_swap(w);
            }
        }
        out.write(reinterpret_cast<const char*>(row.data()),
                  std::streamsize(sizeof(float) * width));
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
    if (magic != "Pf") {
        throw Error(path.string() + ": not a one-channel PFM (magic '" + magic + "')");
    }
    FloatImage img;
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
    img.pixels.resize(std::size_t(img.width) * img.height);
    std::vector<std::uint32_t> row(img.width);
    for (int y = img.height - 1; y >= 0; --y) {
        in.read(reinterpret_cast<char*>(row.data()), std::streamsize(sizeof(float) * img.width));
        if (!in) {
            throw Error(path.string() + ": PFM data truncated");
        }
        if (swap) {
            for (auto& w : row) {
                w = byte_swap(w);
            }
        }
        std::memcpy(img.pixels.data() + std::size_t(y) * img.width, row.data(),
                    sizeof(float) * img.width);
    }
    return img;
}

} // namespace ramus::engine::image
