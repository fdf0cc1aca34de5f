#include "geometry/io/obj_reader.h"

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

// "# ramus: vt = (u, geodesic)" -> {"u", "geodesic"}.
bool parse_vt_naming(std::string_view comment, std::string& first, std::string& second) {
    constexpr std::string_view tag = "ramus: vt = (";
    const std::size_t at = comment.find(tag);
    if (at == std::string_view::npos) {
        return false;
    }
    std::string_view rest = comment.substr(at + tag.size());
    const std::size_t comma = rest.find(',');
    const std::size_t close = rest.find(')');
    if (comma == std::string_view::npos || close == std::string_view::npos || close < comma) {
        return false;
    }
    auto trim = [](std::string_view s) {
        while (!s.empty() && is_space(s.front())) {
            s.remove_prefix(1);
        }
        while (!s.empty() && is_space(s.back())) {
            s.remove_suffix(1);
        }
        return std::string(s);
    };
    first = trim(rest.substr(0, comma));
    second = trim(rest.substr(comma + 1, close - comma - 1));
    return !first.empty() && !second.empty() && first != second;
}

} // namespace

Mesh parse_obj(std::string_view text, std::string_view name_view) {
    const std::string name(name_view);
    MeshBuilder builder;
    std::vector<double> texcoords; // 2 per vt
    std::vector<int> corner_vt;    // vt index per triangle corner (-1 none), parallel to triangles
    std::vector<int> polygon;      // vertex indices of the current face
    std::vector<int> polygon_vt;
    std::string vt_first = "tex_u";
    std::string vt_second = "tex_v";

    LineReader lines(text);
    std::string_view line;
    auto fail = [&](const std::string& what) -> IoError {
        return IoError(name + ":" + std::to_string(lines.line_number()) + ": " + what);
    };
    auto resolve = [&](std::int64_t index, std::int64_t count, const char* kind) -> int {
        // OBJ indices are 1-based; negative ones count back from the newest element.
        std::int64_t resolved = index > 0 ? index - 1 : count + index;
        if (index == 0) {
            throw InvalidInput(name + ":" + std::to_string(lines.line_number()) + ": " + kind +
                               " index 0 (OBJ indices start at 1)");
        }
        if (resolved < 0 || resolved >= count) {
            throw InvalidInput(name + ":" + std::to_string(lines.line_number()) + ": " + kind +
                               " index " + std::to_string(index) + " out of range (" +
                               std::to_string(count) + " defined so far)");
        }
        return static_cast<int>(resolved);
    };

    while (lines.next(line)) {
        std::string_view rest = line;
        const std::string_view keyword = next_token(rest);
        if (keyword.empty()) {
            continue;
        }
        if (keyword[0] == '#') {
            parse_vt_naming(line, vt_first, vt_second);
            continue;
        }
        if (keyword == "v") {
            double xyz[3];
            for (double& c : xyz) {
                if (!parse_double(next_token(rest), c)) {
                    throw fail("malformed vertex line");
                }
            }
            if (builder.vertex_count() >= std::numeric_limits<int>::max()) {
                throw InvalidInput(name + ": more than 2^31-1 vertices");
            }
            builder.add_vertex(xyz[0], xyz[1], xyz[2]);
        } else if (keyword == "vt") {
            double uv[2] = {0.0, 0.0};
            if (!parse_double(next_token(rest), uv[0])) {
                throw fail("malformed texture coordinate line");
            }
            const std::string_view second = next_token(rest);
            if (!second.empty() && !parse_double(second, uv[1])) {
                throw fail("malformed texture coordinate line");
            }
            texcoords.push_back(uv[0]);
            texcoords.push_back(uv[1]);
        } else if (keyword == "f") {
            polygon.clear();
            polygon_vt.clear();
            for (std::string_view token = next_token(rest); !token.empty();
                 token = next_token(rest)) {
                std::int64_t v = 0;
                std::string_view after;
                if (!parse_int64_prefix(token, v, after)) {
                    throw fail("malformed face corner '" + std::string(token) + "'");
                }
                polygon.push_back(resolve(v, builder.vertex_count(), "vertex"));
                int vt = -1;
                std::int64_t t = 0;
                std::string_view tail;
                if (!after.empty() && after.front() != '/') {
                    if (!parse_int64_prefix(after, t, tail)) {
                        throw fail("malformed face corner '" + std::string(token) + "'");
                    }
                    vt = resolve(t, static_cast<std::int64_t>(texcoords.size() / 2),
                                 "texture coordinate");
                }
                polygon_vt.push_back(vt);
            }
            if (polygon.size() < 3) {
                throw fail("face with fewer than 3 corners");
            }
            io_detail::MeshBuilder::check_polygon_size(polygon.size(), name);
            for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
                builder.add_triangle(polygon[0], polygon[k], polygon[k + 1]);
                corner_vt.push_back(polygon_vt[0]);
                corner_vt.push_back(polygon_vt[k]);
                corner_vt.push_back(polygon_vt[k + 1]);
            }
        }
        // vn, vp, l, p, o, g, s, usemtl, mtllib, ...: not geometry we use.
    }

    const std::int64_t nv = builder.vertex_count();
    // Per-vertex texture coordinates, when they are per vertex (no seams, every corner has one).
    std::vector<int> vertex_vt;
    bool per_vertex_vt = !texcoords.empty() && !corner_vt.empty();
    if (per_vertex_vt) {
        vertex_vt.assign(static_cast<std::size_t>(nv), -1);
        for (std::size_t c = 0; c < corner_vt.size() && per_vertex_vt; ++c) {
            const int v = builder.triangles[c];
            const int t = corner_vt[c];
            int& slot = vertex_vt[static_cast<std::size_t>(v)];
            if (t < 0 || (slot >= 0 && slot != t)) {
                per_vertex_vt = false;
            }
            slot = t;
        }
    }
    Mesh mesh = builder.to_mesh();
    if (per_vertex_vt) {
        Eigen::VectorXd a = Eigen::VectorXd::Constant(nv, std::numeric_limits<double>::quiet_NaN());
        Eigen::VectorXd b = a;
        for (std::int64_t v = 0; v < nv; ++v) {
            const int t = vertex_vt[static_cast<std::size_t>(v)];
            if (t >= 0) {
                a[v] = texcoords[static_cast<std::size_t>(2 * t)];
                b[v] = texcoords[static_cast<std::size_t>(2 * t + 1)];
            }
        }
        // Vertices no face uses have no coordinate; NaN marks them (cleaning drops them).
        mesh.vertex_fields[vt_first] = std::move(a);
        mesh.vertex_fields[vt_second] = std::move(b);
    }
    validate_mesh(mesh, name);
    return mesh;
}

Mesh read_obj(const std::filesystem::path& path) {
    const FileBytes bytes = read_file_bytes(path);
    return parse_obj(bytes.view(), display_name(path));
}

} // namespace ramus::geometry
