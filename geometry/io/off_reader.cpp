#include "geometry/io/off_reader.h"

#include "geometry/error.h"
#include "geometry/io/detail/file_bytes.h"
#include "geometry/io/detail/mesh_builder.h"
#include "geometry/io/detail/text_scanner.h"
#include "geometry/mesh/validate_mesh.h"

#include <limits>
#include <string>
#include <vector>

namespace ramus::geometry {

using namespace io_detail;

namespace {

// Next line with content, comments removed.
bool next_content_line(LineReader& lines, std::string_view& line) {
    while (lines.next(line)) {
        const std::size_t hash = line.find('#');
        if (hash != std::string_view::npos) {
            line = line.substr(0, hash);
        }
        std::string_view probe = line;
        if (!next_token(probe).empty()) {
            return true;
        }
    }
    return false;
}

} // namespace

Mesh parse_off(std::string_view text, std::string_view name_view) {
    const std::string name(name_view);
    LineReader lines(text);
    std::string_view line;
    auto fail = [&](const std::string& what) {
        return IoError(name + ":" + std::to_string(lines.line_number()) + ": " + what);
    };
    if (!next_content_line(lines, line)) {
        throw IoError(name + ": empty OFF file");
    }
    std::string_view rest = line;
    const std::string_view keyword = next_token(rest);
    const bool keyword_ok = keyword.size() >= 3 && keyword.substr(keyword.size() - 3) == "OFF" &&
                            keyword.find_first_not_of("CNST") == keyword.size() - 3;
    if (!keyword_ok) {
        if (keyword.find("OFF") != std::string_view::npos) {
            throw fail("unsupported OFF variant '" + std::string(keyword) + "'");
        }
        throw fail("not an OFF file (missing 'OFF' keyword)");
    }
    // The counts may follow on the same line or on the next content line.
    std::string_view counts = rest;
    if (next_token(rest).empty()) {
        if (!next_content_line(lines, counts)) {
            throw IoError(name + ": OFF file ends before the element counts");
        }
    }
    std::int64_t nv = 0;
    std::int64_t nf = 0;
    if (!parse_int64(next_token(counts), nv) || !parse_int64(next_token(counts), nf) || nv < 0 ||
        nf < 0) {
        throw fail("malformed OFF counts line");
    }
    // Each vertex line holds at least "0 0 0\n" (6 bytes), each face at least "3 0 1 2\n" (8).
    const std::uint64_t left = lines.remaining_bytes();
    if (static_cast<std::uint64_t>(nv) > left / 6 || static_cast<std::uint64_t>(nf) > left / 8 ||
        static_cast<std::uint64_t>(nv) * 6 + static_cast<std::uint64_t>(nf) * 8 > left + 1) {
        throw IoError(name + ": OFF header claims " + std::to_string(nv) + " vertices and " +
                      std::to_string(nf) + " faces but the file is too small to hold them " +
                      "(truncated or corrupt)");
    }
    MeshBuilder builder;
    builder.positions.reserve(static_cast<std::size_t>(nv) * 3);
    builder.triangles.reserve(static_cast<std::size_t>(nf) * 3);
    for (std::int64_t i = 0; i < nv; ++i) {
        if (!next_content_line(lines, line)) {
            throw IoError(name + ": OFF file ends after " + std::to_string(i) + " of " +
                          std::to_string(nv) + " vertices (truncated?)");
        }
        double xyz[3];
        for (double& c : xyz) {
            if (!parse_double(next_token(line), c)) {
                throw fail("malformed OFF vertex line");
            }
        }
        builder.add_vertex(xyz[0], xyz[1], xyz[2]);
    }
    std::vector<int> polygon;
    for (std::int64_t f = 0; f < nf; ++f) {
        if (!next_content_line(lines, line)) {
            throw IoError(name + ": OFF file ends after " + std::to_string(f) + " of " +
                          std::to_string(nf) + " faces (truncated?)");
        }
        std::int64_t n = 0;
        if (!parse_int64(next_token(line), n) || n < 0 ||
            static_cast<std::uint64_t>(n) > line.size()) {
            throw fail("malformed OFF face line");
        }
        polygon.clear();
        for (std::int64_t k = 0; k < n; ++k) {
            std::int64_t v = 0;
            if (!parse_int64(next_token(line), v)) {
                throw fail("malformed OFF face line");
            }
            if (v < 0 || v >= nv) {
                throw InvalidInput(name + ":" + std::to_string(lines.line_number()) +
                                   ": face references vertex " + std::to_string(v) +
                                   " but there are " + std::to_string(nv) + " vertices");
            }
            polygon.push_back(static_cast<int>(v));
        }
        builder.add_polygon(polygon.data(), polygon.size(), name);
    }
    Mesh mesh = builder.to_mesh();
    validate_mesh(mesh, name);
    return mesh;
}

Mesh read_off(const std::filesystem::path& path) {
    const FileBytes bytes = read_file_bytes(path);
    return parse_off(bytes.view(), display_name(path));
}

} // namespace ramus::geometry
