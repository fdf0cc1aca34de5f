#include "geometry/io/ply_reader.h"

#include "geometry/error.h"
#include "geometry/io/detail/byte_order.h"
#include "geometry/io/detail/file_bytes.h"
#include "geometry/io/detail/mesh_builder.h"
#include "geometry/io/detail/text_scanner.h"
#include "geometry/mesh/validate_mesh.h"

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace ramus::geometry {

using namespace io_detail;

namespace {

enum class PlyType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

std::optional<PlyType> parse_type(std::string_view t) {
    if (t == "char" || t == "int8")
        return PlyType::int8;
    if (t == "uchar" || t == "uint8")
        return PlyType::uint8;
    if (t == "short" || t == "int16")
        return PlyType::int16;
    if (t == "ushort" || t == "uint16")
        return PlyType::uint16;
    if (t == "int" || t == "int32")
        return PlyType::int32;
    if (t == "uint" || t == "uint32")
        return PlyType::uint32;
    if (t == "float" || t == "float32")
        return PlyType::float32;
    if (t == "double" || t == "float64")
        return PlyType::float64;
    return std::nullopt;
}

std::size_t type_size(PlyType t) {
    switch (t) {
    case PlyType::int8:
    case PlyType::uint8:
        return 1;
    case PlyType::int16:
    case PlyType::uint16:
        return 2;
    case PlyType::int32:
    case PlyType::uint32:
    case PlyType::float32:
        return 4;
    case PlyType::float64:
        return 8;
    }
    return 0;
}

bool is_integer_type(PlyType t) {
    return t != PlyType::float32 && t != PlyType::float64;
}

struct PlyProperty {
    std::string name;
    PlyType type = PlyType::float32;
    bool is_list = false;
    PlyType count_type = PlyType::uint8;
};

struct PlyElement {
    std::string name;
    std::int64_t count = 0;
    std::vector<PlyProperty> properties;
};

enum class PlyFormat { ascii, binary_le, binary_be };

struct PlyHeader {
    PlyFormat format = PlyFormat::ascii;
    std::vector<PlyElement> elements;
    std::size_t body_offset = 0;
};

PlyHeader parse_header(std::string_view bytes, const std::string& name) {
    if (bytes.size() < 4 || bytes.substr(0, 3) != "ply" || (bytes[3] != '\n' && bytes[3] != '\r')) {
        throw IoError(name + ": not a PLY file (missing 'ply' magic line)");
    }
    PlyHeader header;
    LineReader lines(bytes);
    std::string_view line;
    lines.next(line); // "ply"
    bool have_format = false;
    bool ended = false;
    auto fail = [&](const std::string& what) {
        return IoError(name + ": PLY header line " + std::to_string(lines.line_number()) + ": " +
                       what);
    };
    while (lines.next(line)) {
        std::string_view rest = line;
        const std::string_view keyword = next_token(rest);
        if (keyword.empty() || keyword == "comment" || keyword == "obj_info") {
            continue;
        }
        if (keyword == "end_header") {
            ended = true;
            header.body_offset = lines.position();
            break;
        }
        if (keyword == "format") {
            const std::string_view f = next_token(rest);
            if (f == "ascii")
                header.format = PlyFormat::ascii;
            else if (f == "binary_little_endian")
                header.format = PlyFormat::binary_le;
            else if (f == "binary_big_endian")
                header.format = PlyFormat::binary_be;
            else
                throw fail("unknown format '" + std::string(f) + "'");
            have_format = true;
        } else if (keyword == "element") {
            PlyElement element;
            element.name = std::string(next_token(rest));
            if (element.name.empty() || !parse_int64(next_token(rest), element.count) ||
                element.count < 0) {
                throw fail("malformed element line");
            }
            header.elements.push_back(std::move(element));
        } else if (keyword == "property") {
            if (header.elements.empty()) {
                throw fail("property before any element");
            }
            PlyProperty property;
            std::string_view type = next_token(rest);
            if (type == "list") {
                property.is_list = true;
                const auto count_type = parse_type(next_token(rest));
                if (!count_type || !is_integer_type(*count_type)) {
                    throw fail("list count type must be an integer type");
                }
                property.count_type = *count_type;
                type = next_token(rest);
            }
            const auto value_type = parse_type(type);
            if (!value_type) {
                throw fail("unknown property type '" + std::string(type) + "'");
            }
            property.type = *value_type;
            property.name = std::string(next_token(rest));
            if (property.name.empty()) {
                throw fail("property without a name");
            }
            header.elements.back().properties.push_back(std::move(property));
        } else {
            throw fail("unknown keyword '" + std::string(keyword) + "'");
        }
    }
    if (!ended) {
        throw IoError(name + ": PLY header has no end_header line (truncated file?)");
    }
    if (!have_format) {
        throw IoError(name + ": PLY header has no format line");
    }
    return header;
}

// A binary scalar of `type` at p as a double.
double decode(PlyType type, const unsigned char* p, bool be) {
    switch (type) {
    case PlyType::int8:
        return static_cast<double>(static_cast<std::int8_t>(p[0]));
    case PlyType::uint8:
        return static_cast<double>(p[0]);
    case PlyType::int16:
        return load<std::int16_t>(p, be);
    case PlyType::uint16:
        return load<std::uint16_t>(p, be);
    case PlyType::int32:
        return load<std::int32_t>(p, be);
    case PlyType::uint32:
        return load<std::uint32_t>(p, be);
    case PlyType::float32:
        return static_cast<double>(load<float>(p, be));
    case PlyType::float64:
        return load<double>(p, be);
    }
    return 0.0;
}

// The reader's view of one property: where its values go.
struct PropertyTarget {
    enum Kind { skip, coordinate, field, faces } kind = skip;
    int slot = 0; // coordinate axis or field index
};

class BodyReader {
public:
    BodyReader(std::string_view bytes, std::size_t offset, PlyFormat format, std::string name)
        : bytes_(bytes), pos_(offset), format_(format), name_(std::move(name)),
          text_(bytes.substr(offset)) {}

    [[nodiscard]] std::size_t remaining() const {
        return format_ == PlyFormat::ascii ? text_.size() : bytes_.size() - pos_;
    }

    double scalar(PlyType type) {
        if (format_ == PlyFormat::ascii) {
            const std::string_view token = next_token(text_);
            double value = 0.0;
            if (token.empty()) {
                throw IoError(name_ + ": PLY data ends early (truncated file?)");
            }
            if (!parse_double(token, value)) {
                throw IoError(name_ + ": PLY data has a malformed number '" + std::string(token) +
                              "'");
            }
            // A float property holds a float: shortest-text writers rely on this rounding.
            return type == PlyType::float32 ? static_cast<double>(static_cast<float>(value))
                                            : value;
        }
        const std::size_t size = type_size(type);
        if (bytes_.size() - pos_ < size) {
            throw IoError(name_ + ": PLY data ends early (truncated file?)");
        }
        const auto* p = reinterpret_cast<const unsigned char*>(bytes_.data()) + pos_;
        pos_ += size;
        return decode(type, p, format_ == PlyFormat::binary_be);
    }

    /// Binary: the next n bytes, or nullptr (nothing consumed) when fewer remain.
    const unsigned char* take(std::size_t n) {
        if (bytes_.size() - pos_ < n) {
            return nullptr;
        }
        const auto* p = reinterpret_cast<const unsigned char*>(bytes_.data()) + pos_;
        pos_ += n;
        return p;
    }

    std::int64_t integer(PlyType type, const char* what) {
        const double value = scalar(type);
        if (!std::isfinite(value) || value != std::floor(value) || std::fabs(value) > 9.0e15) {
            throw IoError(name_ + ": PLY " + what + " is not an integer");
        }
        return static_cast<std::int64_t>(value);
    }

    std::int64_t list_count(const PlyProperty& property) {
        const std::int64_t n = integer(property.count_type, "list length");
        if (n < 0) {
            throw IoError(name_ + ": PLY list '" + property.name + "' has a negative length");
        }
        // Each list entry needs at least its own bytes (binary) or 2 characters (ascii).
        const std::size_t per = format_ == PlyFormat::ascii ? 2 : type_size(property.type);
        if (static_cast<std::uint64_t>(n) > remaining() / per) {
            throw IoError(name_ + ": PLY list '" + property.name + "' claims " + std::to_string(n) +
                          " entries, more than the file holds (truncated?)");
        }
        return n;
    }

    void skip_property(const PlyProperty& property) {
        if (!property.is_list) {
            scalar(property.type);
            return;
        }
        const std::int64_t n = list_count(property);
        if (format_ == PlyFormat::ascii) {
            for (std::int64_t i = 0; i < n; ++i) {
                scalar(property.type);
            }
        } else {
            pos_ += static_cast<std::size_t>(n) * type_size(property.type);
        }
    }

    // Smallest number of bytes one entry of `element` can occupy.
    [[nodiscard]] std::size_t min_entry_bytes(const PlyElement& element) const {
        std::size_t bytes = 0;
        for (const PlyProperty& p : element.properties) {
            if (format_ == PlyFormat::ascii) {
                bytes += 2; // one digit and one separator
            } else {
                bytes += p.is_list ? type_size(p.count_type) : type_size(p.type);
            }
        }
        return bytes;
    }

private:
    std::string_view bytes_;
    std::size_t pos_;
    PlyFormat format_;
    std::string name_;
    std::string_view text_;
};

} // namespace

Mesh parse_ply(std::string_view bytes, std::string_view name_view) {
    const std::string name(name_view);
    const PlyHeader header = parse_header(bytes, name);
    BodyReader body(bytes, header.body_offset, header.format, name);

    MeshBuilder builder;
    std::vector<std::string> field_names;
    std::vector<std::vector<double>> field_values;
    bool have_vertices = false;
    bool have_faces = false;
    std::vector<int> polygon;

    for (const PlyElement& element : header.elements) {
        const std::size_t min_bytes = body.min_entry_bytes(element);
        if (element.count > 0 && min_bytes > 0 &&
            static_cast<std::uint64_t>(element.count) > body.remaining() / min_bytes) {
            throw IoError(name + ": PLY header claims " + std::to_string(element.count) + " " +
                          element.name + " elements but the file is too small to hold them " +
                          "(truncated or corrupt)");
        }
        if (element.count > 0 && min_bytes == 0) {
            continue; // an element without properties occupies no bytes
        }
        const bool is_vertex = element.name == "vertex" && !have_vertices;
        const bool is_face = element.name == "face" && !have_faces;
        std::vector<PropertyTarget> targets(element.properties.size());
        if (is_vertex) {
            have_vertices = true;
            if (element.count > std::numeric_limits<int>::max()) {
                throw InvalidInput(name + ": PLY header claims " + std::to_string(element.count) +
                                   " vertices, more than 2^31-1");
            }
            int axes_found = 0;
            for (std::size_t i = 0; i < element.properties.size(); ++i) {
                const PlyProperty& p = element.properties[i];
                if (p.is_list) {
                    continue;
                }
                if (p.name == "x" || p.name == "y" || p.name == "z") {
                    targets[i] = {PropertyTarget::coordinate, p.name[0] - 'x'};
                    axes_found |= 1 << (p.name[0] - 'x');
                } else {
                    targets[i] = {PropertyTarget::field, static_cast<int>(field_names.size())};
                    field_names.push_back(p.name);
                }
            }
            if (axes_found != 7) {
                throw IoError(name + ": PLY vertex element lacks x, y or z");
            }
            field_values.assign(field_names.size(), {});
            for (auto& values : field_values) {
                values.reserve(static_cast<std::size_t>(element.count));
            }
            builder.positions.reserve(static_cast<std::size_t>(element.count) * 3);
        } else if (is_face) {
            have_faces = true;
            int chosen = -1;
            int lists = 0;
            for (std::size_t i = 0; i < element.properties.size(); ++i) {
                const PlyProperty& p = element.properties[i];
                if (!p.is_list) {
                    continue;
                }
                ++lists;
                if (p.name == "vertex_indices" || p.name == "vertex_index") {
                    chosen = static_cast<int>(i);
                }
            }
            if (chosen < 0 && lists == 1) {
                for (std::size_t i = 0; i < element.properties.size(); ++i) {
                    if (element.properties[i].is_list) {
                        chosen = static_cast<int>(i);
                    }
                }
            }
            if (chosen < 0) {
                throw IoError(name + ": PLY face element has no vertex_indices list");
            }
            if (!is_integer_type(element.properties[static_cast<std::size_t>(chosen)].type)) {
                // Tolerated: some writers use float lists; values must still be integers.
            }
            targets[static_cast<std::size_t>(chosen)] = {PropertyTarget::faces, 0};
            builder.triangles.reserve(static_cast<std::size_t>(element.count) * 3);
        }

        // Binary fast paths (the common layouts; the loop below handles every other): an
        // element of scalars only has fixed-size entries, bounds-checked once; a face element
        // of one integer list reads its counts and indices straight from the bytes.
        const bool binary = header.format != PlyFormat::ascii;
        const bool be = header.format == PlyFormat::binary_be;
        bool scalars_only = true;
        std::size_t stride = 0;
        std::vector<std::size_t> offsets;
        for (const PlyProperty& p : element.properties) {
            scalars_only = scalars_only && !p.is_list;
            offsets.push_back(stride);
            stride += type_size(p.type);
        }
        if (binary && scalars_only) {
            const unsigned char* data = body.take(static_cast<std::size_t>(element.count) * stride);
            if (data == nullptr) {
                throw IoError(name + ": PLY data ends early (truncated file?)");
            }
            for (std::int64_t e = 0; e < element.count; ++e) {
                const unsigned char* entry = data + static_cast<std::size_t>(e) * stride;
                double xyz[3] = {0.0, 0.0, 0.0};
                for (std::size_t i = 0; i < element.properties.size(); ++i) {
                    const PropertyTarget& t = targets[i];
                    if (t.kind == PropertyTarget::coordinate) {
                        xyz[t.slot] = decode(element.properties[i].type, entry + offsets[i], be);
                    } else if (t.kind == PropertyTarget::field) {
                        field_values[static_cast<std::size_t>(t.slot)].push_back(
                            decode(element.properties[i].type, entry + offsets[i], be));
                    }
                }
                if (is_vertex) {
                    builder.add_vertex(xyz[0], xyz[1], xyz[2]);
                }
            }
            continue;
        }
        if (binary && is_face && element.properties.size() == 1 &&
            is_integer_type(element.properties[0].type)) {
            const PlyProperty& p = element.properties[0];
            const std::size_t count_size = type_size(p.count_type);
            const std::size_t index_size = type_size(p.type);
            for (std::int64_t e = 0; e < element.count; ++e) {
                const unsigned char* c = body.take(count_size);
                if (c == nullptr) {
                    throw IoError(name + ": PLY data ends early (truncated file?)");
                }
                const double count = decode(p.count_type, c, be);
                if (count < 0.0) {
                    throw IoError(name + ": PLY list '" + p.name + "' has a negative length");
                }
                const auto n = static_cast<std::uint64_t>(count);
                const unsigned char* q =
                    n <= body.remaining() / index_size ? body.take(n * index_size) : nullptr;
                if (q == nullptr) {
                    throw IoError(name + ": PLY list '" + p.name + "' claims " + std::to_string(n) +
                                  " entries, more than the file holds (truncated?)");
                }
                MeshBuilder::check_polygon_size(n, name);
                polygon.clear();
                for (std::uint64_t k = 0; k < n; ++k) {
                    const double v = decode(p.type, q + k * index_size, be);
                    if (v < 0.0 || v > std::numeric_limits<int>::max()) {
                        throw InvalidInput(
                            name + ": PLY face " + std::to_string(e) + " has vertex index " +
                            std::to_string(static_cast<std::int64_t>(v)) + " out of range");
                    }
                    polygon.push_back(static_cast<int>(v));
                }
                builder.add_polygon(polygon.data(), polygon.size(), name);
            }
            continue;
        }
        for (std::int64_t e = 0; e < element.count; ++e) {
            double xyz[3] = {0.0, 0.0, 0.0};
            for (std::size_t i = 0; i < element.properties.size(); ++i) {
                const PlyProperty& p = element.properties[i];
                const PropertyTarget& t = targets[i];
                switch (t.kind) {
                case PropertyTarget::skip:
                    body.skip_property(p);
                    break;
                case PropertyTarget::coordinate:
                    xyz[t.slot] = body.scalar(p.type);
                    break;
                case PropertyTarget::field:
                    field_values[static_cast<std::size_t>(t.slot)].push_back(body.scalar(p.type));
                    break;
                case PropertyTarget::faces: {
                    const std::int64_t n = body.list_count(p);
                    polygon.clear();
                    for (std::int64_t k = 0; k < n; ++k) {
                        const std::int64_t v = body.integer(p.type, "vertex index");
                        if (v < 0 || v > std::numeric_limits<int>::max()) {
                            throw InvalidInput(name + ": PLY face " + std::to_string(e) +
                                               " has vertex index " + std::to_string(v) +
                                               " out of range");
                        }
                        polygon.push_back(static_cast<int>(v));
                    }
                    builder.add_polygon(polygon.data(), polygon.size(), name);
                    break;
                }
                }
            }
            if (is_vertex) {
                builder.add_vertex(xyz[0], xyz[1], xyz[2]);
            }
        }
    }
    if (!have_vertices) {
        throw InvalidInput(name + ": PLY file has no vertex element");
    }
    if (!have_faces) {
        throw InvalidInput(name + ": no triangles (PLY file has no face element)");
    }
    Mesh mesh = builder.to_mesh();
    for (std::size_t i = 0; i < field_names.size(); ++i) {
        mesh.vertex_fields[field_names[i]] = Eigen::Map<const Eigen::VectorXd>(
            field_values[i].data(), static_cast<Eigen::Index>(field_values[i].size()));
    }
    validate_mesh(mesh, name);
    return mesh;
}

Mesh read_ply(const std::filesystem::path& path) {
    const FileBytes bytes = read_file_bytes(path);
    return parse_ply(bytes.view(), display_name(path));
}

} // namespace ramus::geometry
