#include "geometry/io/stl_reader.h"

#include "geometry/error.h"
#include "geometry/io/detail/byte_order.h"
#include "geometry/io/detail/file_bytes.h"
#include "geometry/io/detail/mesh_builder.h"
#include "geometry/io/detail/text_scanner.h"
#include "geometry/mesh/validate_mesh.h"

#include <array>
#include <cstring>
#include <limits>
#include <string>
#include <unordered_map>

namespace ramus::geometry {

using namespace io_detail;

namespace {

// Exact welding key: the bit patterns of the three coordinates (-0 folded onto +0).
struct CornerKey {
    std::array<std::uint64_t, 3> bits;
    bool operator==(const CornerKey&) const = default;
};
struct CornerKeyHash {
    std::size_t operator()(const CornerKey& k) const {
        std::uint64_t h = 1469598103934665603ull;
        for (std::uint64_t b : k.bits) {
            h ^= b + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
        }
        return static_cast<std::size_t>(h);
    }
};

class CornerWelder {
public:
    explicit CornerWelder(MeshBuilder& builder, std::size_t expected) : builder_(builder) {
        index_.reserve(expected);
    }
    int add(double x, double y, double z) {
        CornerKey key{};
        const double c[3] = {x + 0.0, y + 0.0, z + 0.0}; // + 0.0 turns -0 into +0
        for (int k = 0; k < 3; ++k) {
            std::memcpy(&key.bits[static_cast<std::size_t>(k)], &c[k], sizeof(double));
        }
        const auto [it, inserted] =
            index_.try_emplace(key, static_cast<int>(builder_.vertex_count()));
        if (inserted) {
            builder_.add_vertex(x, y, z);
        }
        return it->second;
    }

private:
    MeshBuilder& builder_;
    std::unordered_map<CornerKey, int, CornerKeyHash> index_;
};

Mesh parse_binary(std::string_view bytes, std::uint32_t count, const std::string& name) {
    if (count > static_cast<std::uint32_t>(std::numeric_limits<int>::max() / 3)) {
        throw InvalidInput(name + ": binary STL claims " + std::to_string(count) +
                           " triangles, too many");
    }
    MeshBuilder builder;
    builder.triangles.reserve(static_cast<std::size_t>(count) * 3);
    CornerWelder welder(builder, static_cast<std::size_t>(count) / 2 + 3);
    const auto* p = reinterpret_cast<const unsigned char*>(bytes.data()) + 84;
    for (std::uint32_t t = 0; t < count; ++t, p += 50) {
        int corner[3];
        for (int c = 0; c < 3; ++c) {
            const unsigned char* q = p + 12 + 12 * c; // skip the facet normal
            corner[c] = welder.add(load<float>(q, false), load<float>(q + 4, false),
                                   load<float>(q + 8, false));
        }
        builder.add_triangle(corner[0], corner[1], corner[2]);
    }
    return builder.to_mesh();
}

Mesh parse_ascii(std::string_view text, const std::string& name) {
    MeshBuilder builder;
    CornerWelder welder(builder, text.size() / 200 + 3);
    int corners[3];
    int in_facet = 0;
    LineReader lines(text);
    std::string_view line;
    while (lines.next(line)) {
        std::string_view rest = line;
        const std::string_view keyword = next_token(rest);
        if (keyword != "vertex") {
            if (keyword == "endloop" && in_facet != 0) {
                throw IoError(name + ":" + std::to_string(lines.line_number()) +
                              ": STL facet with " + std::to_string(in_facet) +
                              " vertices (expected 3)");
            }
            continue;
        }
        double xyz[3];
        for (double& c : xyz) {
            if (!parse_double(next_token(rest), c)) {
                throw IoError(name + ":" + std::to_string(lines.line_number()) +
                              ": malformed STL vertex line");
            }
        }
        corners[in_facet++] = welder.add(xyz[0], xyz[1], xyz[2]);
        if (in_facet == 3) {
            builder.add_triangle(corners[0], corners[1], corners[2]);
            in_facet = 0;
        }
    }
    if (in_facet != 0) {
        throw IoError(name + ": ascii STL ends inside a facet (truncated file?)");
    }
    return builder.to_mesh();
}

} // namespace

Mesh parse_stl(std::string_view bytes, std::string_view name_view) {
    const std::string name(name_view);
    Mesh mesh;
    const bool starts_solid = bytes.substr(0, 5) == "solid";
    if (bytes.size() >= 84) {
        const auto count =
            load<std::uint32_t>(reinterpret_cast<const unsigned char*>(bytes.data()) + 80, false);
        const std::uint64_t expected = 84 + 50ull * count;
        if (expected == bytes.size()) {
            mesh = parse_binary(bytes, count, name);
            validate_mesh(mesh, name);
            return mesh;
        }
        if (!starts_solid) {
            throw IoError(name + ": binary STL header claims " + std::to_string(count) +
                          " triangles (" + std::to_string(expected) + " bytes) but the file has " +
                          std::to_string(bytes.size()) + " bytes (truncated or not an STL file)");
        }
    } else if (!starts_solid) {
        throw IoError(name + ": too short for a binary STL (" + std::to_string(bytes.size()) +
                      " bytes) and not an ascii STL");
    }
    if (bytes.find('\0') != std::string_view::npos) {
        throw IoError(name + ": STL starts with 'solid' but is neither valid ascii nor a " +
                      "binary STL of consistent size (truncated?)");
    }
    mesh = parse_ascii(bytes, name);
    validate_mesh(mesh, name);
    return mesh;
}

Mesh read_stl(const std::filesystem::path& path) {
    const FileBytes bytes = read_file_bytes(path);
    return parse_stl(bytes.view(), display_name(path));
}

} // namespace ramus::geometry
