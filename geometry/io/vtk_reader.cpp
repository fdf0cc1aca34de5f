#include "geometry/io/vtk_reader.h"

#include "geometry/error.h"
#include "geometry/io/detail/byte_order.h"
#include "geometry/io/detail/file_bytes.h"
#include "geometry/io/detail/mesh_builder.h"
#include "geometry/io/detail/text_scanner.h"
#include "geometry/mesh/validate_mesh.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace ramus::geometry {

using namespace io_detail;

namespace {

std::size_t vtk_type_size(std::string_view type) {
    if (type == "bit")
        return 0;
    if (type == "char" || type == "unsigned_char")
        return 1;
    if (type == "short" || type == "unsigned_short")
        return 2;
    if (type == "int" || type == "unsigned_int" || type == "float")
        return 4;
    if (type == "long" || type == "unsigned_long" || type == "double" || type == "vtkIdType")
        return 8;
    return 0;
}

// Cursor over the file: keyword lines in text, data blocks in text or big-endian binary.
class VtkCursor {
public:
    VtkCursor(std::string_view bytes, std::string name) : bytes_(bytes), name_(std::move(name)) {}

    bool line(std::string_view& out) {
        while (pos_ < bytes_.size()) {
            const std::size_t end = bytes_.find('\n', pos_);
            const std::size_t stop = end == std::string_view::npos ? bytes_.size() : end;
            out = bytes_.substr(pos_, stop - pos_);
            pos_ = end == std::string_view::npos ? bytes_.size() : end + 1; // never past the end
            if (!out.empty() && out.back() == '\r') {
                out.remove_suffix(1);
            }
            std::string_view probe = out;
            if (!next_token(probe).empty()) {
                return true;
            }
        }
        return false;
    }

    [[nodiscard]] std::size_t remaining() const {
        return pos_ >= bytes_.size() ? 0 : bytes_.size() - pos_;
    }

    // Reads `count` values of `type` as doubles.
    std::vector<double> values(std::size_t count, std::string_view type, bool binary) {
        const std::size_t size = vtk_type_size(type);
        if (size == 0) {
            throw IoError(name_ + ": unsupported VTK data type '" + std::string(type) + "'");
        }
        const std::size_t per = binary ? size : 2;
        if (count > remaining() / per) {
            throw IoError(name_ + ": VTK file claims " + std::to_string(count) +
                          " values but is too small to hold them (truncated or corrupt)");
        }
        std::vector<double> out(count);
        if (binary) {
            const auto* p = reinterpret_cast<const unsigned char*>(bytes_.data()) + pos_;
            for (std::size_t i = 0; i < count; ++i, p += size) {
                out[i] = decode(p, type);
            }
            pos_ += count * size;
            return out;
        }
        std::string_view text = bytes_.substr(pos_);
        const std::size_t before = text.size();
        for (std::size_t i = 0; i < count; ++i) {
            const std::string_view token = next_token(text);
            if (token.empty()) {
                throw IoError(name_ + ": VTK data ends early (truncated file?)");
            }
            if (!parse_double(token, out[i])) {
                throw IoError(name_ + ": VTK data has a malformed number '" + std::string(token) +
                              "'");
            }
        }
        pos_ += before - text.size();
        if (type == "float") {
            for (double& v : out) {
                v = static_cast<double>(static_cast<float>(v));
            }
        }
        return out;
    }

private:
    static double decode(const unsigned char* p, std::string_view type) {
        if (type == "char")
            return static_cast<std::int8_t>(p[0]);
        if (type == "unsigned_char")
            return p[0];
        if (type == "short")
            return load<std::int16_t>(p, true);
        if (type == "unsigned_short")
            return load<std::uint16_t>(p, true);
        if (type == "int")
            return load<std::int32_t>(p, true);
        if (type == "unsigned_int")
            return load<std::uint32_t>(p, true);
        if (type == "float")
            return load<float>(p, true);
        if (type == "double")
            return load<double>(p, true);
        if (type == "long" || type == "vtkIdType")
            return static_cast<double>(load<std::int64_t>(p, true));
        if (type == "unsigned_long")
            return static_cast<double>(load<std::uint64_t>(p, true));
        return 0.0;
    }

    std::string_view bytes_;
    std::size_t pos_ = 0;
    std::string name_;
};

std::size_t parse_count(std::string_view token, const std::string& name, const char* what) {
    std::int64_t n = 0;
    if (!parse_int64(token, n) || n < 0) {
        throw IoError(name + ": malformed VTK " + what + " line");
    }
    return static_cast<std::size_t>(n);
}

} // namespace

Mesh parse_vtk(std::string_view bytes, std::string_view name_view) {
    const std::string name(name_view);
    if (bytes.substr(0, 14) != "# vtk DataFile") {
        throw IoError(name + ": not a legacy VTK file (missing '# vtk DataFile' line)");
    }
    VtkCursor cursor(bytes, name);
    std::string_view line;
    cursor.line(line); // version
    if (!cursor.line(line)) {
        throw IoError(name + ": VTK file ends after its first line");
    }
    // The title line is free text; then ASCII or BINARY.
    if (!cursor.line(line)) {
        throw IoError(name + ": VTK file ends before ASCII/BINARY");
    }
    std::string_view rest = line;
    const std::string_view mode = next_token(rest);
    if (mode != "ASCII" && mode != "BINARY") {
        throw IoError(name + ": VTK third line must be ASCII or BINARY");
    }
    const bool binary = mode == "BINARY";

    MeshBuilder builder;
    std::map<std::string, Eigen::VectorXd> fields;
    std::size_t point_data_count = 0;
    bool in_point_data = false;
    bool have_points = false;
    while (cursor.line(line)) {
        rest = line;
        const std::string_view keyword = next_token(rest);
        if (keyword == "DATASET") {
            if (next_token(rest) != "POLYDATA") {
                throw IoError(name + ": only VTK POLYDATA datasets are supported");
            }
        } else if (keyword == "POINTS") {
            const std::size_t n = parse_count(next_token(rest), name, "POINTS");
            if (n > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
                throw InvalidInput(name + ": VTK file claims more than 2^31-1 points");
            }
            builder.positions = cursor.values(3 * n, next_token(rest), binary);
            have_points = true;
        } else if (keyword == "POLYGONS" || keyword == "TRIANGLE_STRIPS" || keyword == "VERTICES" ||
                   keyword == "LINES") {
            const std::size_t cells = parse_count(next_token(rest), name, "cell");
            const std::size_t size = parse_count(next_token(rest), name, "cell");
            if (cursor.remaining() < 5 && size > 0) {
                throw IoError(name + ": VTK file ends before its cells (truncated?)");
            }
            std::string_view peek = rest;
            (void)peek;
            const std::vector<double> data = cursor.values(size, "int", binary);
            std::size_t at = 0;
            std::vector<int> cell;
            for (std::size_t c = 0; c < cells; ++c) {
                if (at >= data.size()) {
                    throw IoError(name + ": VTK cell list is shorter than its header says");
                }
                // Checked before the cast: a negative or huge double is UB as size_t (fuzzing).
                const double count = data[at++];
                if (!(count >= 0.0) || count > double(data.size() - at) ||
                    count != std::floor(count)) {
                    throw IoError(name + ": VTK cell has an invalid corner count (" +
                                  std::to_string(count) + ")");
                }
                const auto n = static_cast<std::size_t>(count);
                if (n > data.size() - at) {
                    throw IoError(name + ": VTK cell list is shorter than its header says");
                }
                cell.clear();
                for (std::size_t k = 0; k < n; ++k) {
                    const double v = data[at++];
                    if (!(v >= 0.0) || v > std::numeric_limits<int>::max()) {
                        // %g, not a cast: a huge double does not fit an integer (fuzzing).
                        char value[32];
                        std::snprintf(value, sizeof value, "%g", v);
                        throw InvalidInput(name + ": VTK cell has vertex index " +
                                           std::string(value) + " out of range");
                    }
                    if (v != std::floor(v)) {
                        throw InvalidInput(name + ": VTK cell has a non-integral vertex index (" +
                                           std::to_string(v) + ")");
                    }
                    cell.push_back(static_cast<int>(v));
                }
                if (keyword == "POLYGONS") {
                    builder.add_polygon(cell.data(), cell.size(), name);
                } else if (keyword == "TRIANGLE_STRIPS") {
                    for (std::size_t k = 0; k + 2 < cell.size(); ++k) {
                        if (k % 2 == 0) {
                            builder.add_triangle(cell[k], cell[k + 1], cell[k + 2]);
                        } else {
                            builder.add_triangle(cell[k + 1], cell[k], cell[k + 2]);
                        }
                    }
                }
            }
        } else if (keyword == "OFFSETS" || keyword == "CONNECTIVITY") {
            throw IoError(name + ": VTK 5.1 OFFSETS/CONNECTIVITY cells are not supported");
        } else if (keyword == "POINT_DATA") {
            point_data_count = parse_count(next_token(rest), name, "POINT_DATA");
            in_point_data = true;
        } else if (keyword == "CELL_DATA") {
            break; // nothing after this is per-vertex until another POINT_DATA: stop here
        } else if (keyword == "SCALARS" && in_point_data) {
            const std::string field(next_token(rest));
            const std::string_view type = next_token(rest);
            std::int64_t components = 1;
            const std::string_view comp = next_token(rest);
            if (!comp.empty() &&
                (!parse_int64(comp, components) || components < 1 || components > 4)) {
                throw IoError(name + ": malformed VTK SCALARS line");
            }
            std::string_view table;
            if (!cursor.line(table)) {
                throw IoError(name + ": VTK file ends inside SCALARS");
            }
            std::string_view table_rest = table;
            if (next_token(table_rest) != "LOOKUP_TABLE") {
                throw IoError(name + ": VTK SCALARS without LOOKUP_TABLE line");
            }
            const std::vector<double> v = cursor.values(
                point_data_count * static_cast<std::size_t>(components), type, binary);
            if (components == 1) {
                fields[field] = Eigen::Map<const Eigen::VectorXd>(
                    v.data(), static_cast<Eigen::Index>(v.size()));
            }
        } else if ((keyword == "VECTORS" || keyword == "NORMALS") && in_point_data) {
            next_token(rest);
            cursor.values(point_data_count * 3, next_token(rest), binary);
        } else if (keyword == "FIELD" && in_point_data) {
            next_token(rest);
            const std::size_t arrays = parse_count(next_token(rest), name, "FIELD");
            for (std::size_t a = 0; a < arrays; ++a) {
                std::string_view header;
                if (!cursor.line(header)) {
                    throw IoError(name + ": VTK file ends inside FIELD");
                }
                const std::string field(next_token(header));
                const std::size_t components = parse_count(next_token(header), name, "FIELD");
                const std::size_t tuples = parse_count(next_token(header), name, "FIELD");
                if (components != 0 && tuples > cursor.remaining() / components) {
                    throw IoError(name +
                                  ": VTK FIELD array claims more values than the file holds");
                }
                const std::vector<double> v =
                    cursor.values(components * tuples, next_token(header), binary);
                if (components == 1) {
                    fields[field] = Eigen::Map<const Eigen::VectorXd>(
                        v.data(), static_cast<Eigen::Index>(v.size()));
                }
            }
        } else if (keyword == "METADATA") {
            // Skip until an empty line would be needed; write_vtk never emits metadata.
            throw IoError(name + ": VTK METADATA blocks are not supported");
        }
    }
    if (!have_points) {
        throw InvalidInput(name + ": VTK file has no POINTS");
    }
    Mesh mesh = builder.to_mesh();
    for (auto& [field, values] : fields) {
        if (values.size() == mesh.V.rows()) {
            mesh.vertex_fields[field] = std::move(values);
        }
    }
    validate_mesh(mesh, name);
    return mesh;
}

Mesh read_vtk(const std::filesystem::path& path) {
    const FileBytes bytes = read_file_bytes(path);
    return parse_vtk(bytes.view(), display_name(path));
}

} // namespace ramus::geometry
