// Legacy VTK writer (write_vtk in write_mesh.h): POLYDATA with POINT_DATA scalar arrays, the
// layout ParaView reads directly. Binary legacy VTK is big endian by definition.
#include "geometry/io/detail/byte_order.h"
#include "geometry/io/detail/file_bytes.h"
#include "geometry/io/detail/writer_support.h"
#include "geometry/io/write_mesh.h"

#include <string>

namespace ramus::geometry {

using namespace io_detail;

void write_vtk(const std::filesystem::path& path, const Mesh& mesh, const WriteOptions& options) {
    const std::string name = display_name(path);
    check_writable(mesh, name);
    const std::vector<OutputField> fields = output_fields(mesh, options.extra_fields, name);
    const Eigen::Index nv = mesh.V.rows();
    const Eigen::Index nf = mesh.F.rows();
    const bool ascii = options.ascii;

    std::string out = "# vtk DataFile Version 3.0\nramus mesh\n";
    out += ascii ? "ASCII\n" : "BINARY\n";
    out += "DATASET POLYDATA\n";
    out += "POINTS " + std::to_string(nv) + " float\n";
    for (Eigen::Index i = 0; i < nv; ++i) {
        for (int k = 0; k < 3; ++k) {
            const auto x = static_cast<float>(mesh.V(i, k));
            if (ascii) {
                append_number(out, x);
                out += k < 2 ? ' ' : '\n';
            } else {
                store(out, x, true);
            }
        }
    }
    if (!ascii) {
        out += '\n';
    }
    out += "POLYGONS " + std::to_string(nf) + " " + std::to_string(4 * nf) + "\n";
    for (Eigen::Index t = 0; t < nf; ++t) {
        if (ascii) {
            out += '3';
            for (int k = 0; k < 3; ++k) {
                out += ' ';
                append_number(out, mesh.F(t, k));
            }
            out += '\n';
        } else {
            store(out, std::int32_t{3}, true);
            for (int k = 0; k < 3; ++k) {
                store(out, static_cast<std::int32_t>(mesh.F(t, k)), true);
            }
        }
    }
    if (!ascii) {
        out += '\n';
    }
    if (!fields.empty()) {
        out += "POINT_DATA " + std::to_string(nv) + "\n";
    }
    for (const OutputField& f : fields) {
        const char* type = f.type == FieldType::uint8   ? " unsigned_char 1\n"
                           : f.type == FieldType::int32 ? " int 1\n"
                                                        : " float 1\n";
        out += "SCALARS " + f.name + type;
        out += "LOOKUP_TABLE default\n";
        for (Eigen::Index i = 0; i < nv; ++i) {
            const double v = (*f.values)[i];
            if (f.type == FieldType::int32) {
                if (ascii) {
                    append_number(out, id_int(v));
                    out += '\n';
                } else {
                    store(out, id_int(v), true);
                }
            } else if (f.type == FieldType::uint8) {
                const std::uint8_t b = feature_byte(v);
                if (ascii) {
                    append_number(out, static_cast<int>(b));
                    out += '\n';
                } else {
                    out += static_cast<char>(b);
                }
            } else if (ascii) {
                append_number(out, static_cast<float>(v));
                out += '\n';
            } else {
                store(out, static_cast<float>(v), true);
            }
        }
        if (!ascii) {
            out += '\n';
        }
    }
    write_file_bytes(path, out);
}

} // namespace ramus::geometry
