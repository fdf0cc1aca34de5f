// OBJ, OFF and STL writers (write_obj, write_off, write_stl in write_mesh.h).
#include "geometry/io/detail/byte_order.h"
#include "geometry/io/detail/file_bytes.h"
#include "geometry/io/detail/writer_support.h"
#include "geometry/io/write_mesh.h"

#include <Eigen/Geometry>
#include <string>

namespace ramus::geometry {

using namespace io_detail;

void write_obj(const std::filesystem::path& path, const Mesh& mesh) {
    const std::string name = display_name(path);
    check_writable(mesh, name);
    (void)output_fields(mesh, false, name); // length checks
    const auto u = mesh.vertex_fields.find(kUField);
    const auto g = mesh.vertex_fields.find(kGeodesicField);
    const bool have_u = u != mesh.vertex_fields.end();
    const bool have_g = g != mesh.vertex_fields.end();
    const bool texcoords = have_u || have_g;
    std::string out = "# written by ramus\n";
    if (texcoords) {
        out += "# ramus: vt = (u, geodesic)\n";
    }
    out.reserve(static_cast<std::size_t>(mesh.V.rows()) * (texcoords ? 90 : 50) +
                static_cast<std::size_t>(mesh.F.rows()) * (texcoords ? 40 : 22));
    for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) {
        out += 'v';
        for (int k = 0; k < 3; ++k) {
            out += ' ';
            append_number(out, mesh.V(i, k));
        }
        out += '\n';
    }
    if (texcoords) {
        for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) {
            out += "vt ";
            append_number(out, have_u ? u->second[i] : 0.0);
            out += ' ';
            append_number(out, have_g ? g->second[i] : 0.0);
            out += '\n';
        }
    }
    for (Eigen::Index t = 0; t < mesh.F.rows(); ++t) {
        out += 'f';
        for (int k = 0; k < 3; ++k) {
            out += ' ';
            append_number(out, mesh.F(t, k) + 1);
            if (texcoords) {
                out += '/';
                append_number(out, mesh.F(t, k) + 1);
            }
        }
        out += '\n';
    }
    write_file_bytes(path, out);
}

void write_off(const std::filesystem::path& path, const Mesh& mesh) {
    const std::string name = display_name(path);
    check_writable(mesh, name);
    std::string out = "OFF\n";
    out += std::to_string(mesh.V.rows()) + " " + std::to_string(mesh.F.rows()) + " 0\n";
    for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) {
        for (int k = 0; k < 3; ++k) {
            append_number(out, mesh.V(i, k));
            out += k < 2 ? ' ' : '\n';
        }
    }
    for (Eigen::Index t = 0; t < mesh.F.rows(); ++t) {
        out += '3';
        for (int k = 0; k < 3; ++k) {
            out += ' ';
            append_number(out, mesh.F(t, k));
        }
        out += '\n';
    }
    write_file_bytes(path, out);
}

void write_stl(const std::filesystem::path& path, const Mesh& mesh) {
    const std::string name = display_name(path);
    check_writable(mesh, name);
    std::string out(80, '\0');
    const std::string header = "binary STL written by ramus";
    out.replace(0, header.size(), header);
    store(out, static_cast<std::uint32_t>(mesh.F.rows()), false);
    for (Eigen::Index t = 0; t < mesh.F.rows(); ++t) {
        const Eigen::Vector3d a = mesh.V.row(mesh.F(t, 0));
        const Eigen::Vector3d b = mesh.V.row(mesh.F(t, 1));
        const Eigen::Vector3d c = mesh.V.row(mesh.F(t, 2));
        Eigen::Vector3d n = (b - a).cross(c - a);
        if (n.norm() > 0.0) {
            n.normalize();
        }
        for (int k = 0; k < 3; ++k) {
            store(out, static_cast<float>(n[k]), false);
        }
        for (const Eigen::Vector3d* p : {&a, &b, &c}) {
            for (int k = 0; k < 3; ++k) {
                store(out, static_cast<float>((*p)[k]), false);
            }
        }
        out += std::string(2, '\0'); // attribute byte count
    }
    write_file_bytes(path, out);
}

} // namespace ramus::geometry
