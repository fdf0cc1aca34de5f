// PLY writer (write_ply in write_mesh.h), DESIGN.md "param outputs".
#include "geometry/io/detail/byte_order.h"
#include "geometry/io/detail/file_bytes.h"
#include "geometry/io/detail/writer_support.h"
#include "geometry/io/write_mesh.h"

#include <string>

namespace ramus::geometry {

using namespace io_detail;

void write_ply(const std::filesystem::path& path, const Mesh& mesh, const WriteOptions& options) {
    const std::string name = display_name(path);
    check_writable(mesh, name);
    const std::vector<OutputField> fields = output_fields(mesh, options.extra_fields, name);
    const Eigen::Index nv = mesh.V.rows();
    const Eigen::Index nf = mesh.F.rows();

    std::string out;
    out += "ply\n";
    out += options.ascii ? "format ascii 1.0\n" : "format binary_little_endian 1.0\n";
    out += "comment written by ramus\n";
    out += "element vertex " + std::to_string(nv) + "\n";
    out += "property float x\nproperty float y\nproperty float z\n";
    for (const OutputField& f : fields) {
        const char* type = f.type == FieldType::uint8   ? "uchar "
                           : f.type == FieldType::int32 ? "int "
                                                        : "float ";
        out += std::string("property ") + type + f.name + "\n";
    }
    out += "element face " + std::to_string(nf) + "\n";
    out += "property list uchar int vertex_indices\n";
    out += "end_header\n";

    if (options.ascii) {
        out.reserve(out.size() + static_cast<std::size_t>(nv) * 40 +
                    static_cast<std::size_t>(nf) * 24);
        for (Eigen::Index i = 0; i < nv; ++i) {
            for (int k = 0; k < 3; ++k) {
                if (k > 0) {
                    out += ' ';
                }
                append_number(out, static_cast<float>(mesh.V(i, k)));
            }
            for (const OutputField& f : fields) {
                out += ' ';
                if (f.type == FieldType::uint8) {
                    append_number(out, static_cast<int>(feature_byte((*f.values)[i])));
                } else if (f.type == FieldType::int32) {
                    append_number(out, id_int((*f.values)[i]));
                } else {
                    append_number(out, static_cast<float>((*f.values)[i]));
                }
            }
            out += '\n';
        }
        for (Eigen::Index t = 0; t < nf; ++t) {
            out += '3';
            for (int k = 0; k < 3; ++k) {
                out += ' ';
                append_number(out, mesh.F(t, k));
            }
            out += '\n';
        }
    } else {
        out.reserve(out.size() + static_cast<std::size_t>(nv) * (12 + 4 * fields.size()) +
                    static_cast<std::size_t>(nf) * 13);
        for (Eigen::Index i = 0; i < nv; ++i) {
            for (int k = 0; k < 3; ++k) {
                store(out, static_cast<float>(mesh.V(i, k)), false);
            }
            for (const OutputField& f : fields) {
                if (f.type == FieldType::uint8) {
                    out += static_cast<char>(feature_byte((*f.values)[i]));
                } else if (f.type == FieldType::int32) {
                    store(out, id_int((*f.values)[i]), false);
                } else {
                    store(out, static_cast<float>((*f.values)[i]), false);
                }
            }
        }
        for (Eigen::Index t = 0; t < nf; ++t) {
            out += static_cast<char>(3);
            for (int k = 0; k < 3; ++k) {
                store(out, static_cast<std::int32_t>(mesh.F(t, k)), false);
            }
        }
    }
    write_file_bytes(path, out);
}

} // namespace ramus::geometry
