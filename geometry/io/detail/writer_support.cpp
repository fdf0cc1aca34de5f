#include "geometry/io/detail/writer_support.h"

#include "geometry/error.h"
#include "geometry/io/write_mesh.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <utility>

namespace ramus::geometry::io_detail {

std::vector<OutputField> output_fields(const Mesh& mesh, bool extra, const std::string& file) {
    std::vector<OutputField> out;
    for (const auto& [name, values] : mesh.vertex_fields) {
        if (values.size() != mesh.V.rows()) {
            throw InvalidInput(file + ": vertex field '" + name + "' has " +
                               std::to_string(values.size()) + " values for " +
                               std::to_string(mesh.V.rows()) + " vertices");
        }
    }
    const std::pair<const char*, FieldType> named[] = {{kGeodesicField, FieldType::float32},
                                                       {kUField, FieldType::float32},
                                                       {kFeatureField, FieldType::uint8},
                                                       {kBranchField, FieldType::int32},
                                                       {kBranchUField, FieldType::float32}};
    for (const auto& [name, type] : named) {
        const auto it = mesh.vertex_fields.find(name);
        if (it != mesh.vertex_fields.end()) {
            out.push_back({name, &it->second, type});
        }
    }
    if (extra) {
        for (const auto& [name, values] : mesh.vertex_fields) {
            const std::string& field = name; // (a structured binding cannot be captured in C++17)
            const bool listed = std::any_of(std::begin(named), std::end(named),
                                            [&](const auto& n) { return field == n.first; });
            if (listed || name.empty()) {
                continue;
            }
            std::string clean = name;
            for (char& c : clean) {
                if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
                    c = '_';
                }
            }
            out.push_back({clean, &values, FieldType::float32});
        }
    }
    return out;
}

std::uint8_t feature_byte(double value) {
    if (!(value > 0.0)) {
        return 0;
    }
    if (value >= 255.0) {
        return 255;
    }
    return static_cast<std::uint8_t>(std::lround(value));
}

std::int32_t id_int(double value) {
    if (std::isnan(value)) {
        return -1;
    }
    const double limit = static_cast<double>(std::numeric_limits<std::int32_t>::max());
    return static_cast<std::int32_t>(std::lround(std::clamp(value, -limit, limit)));
}

void check_writable(const Mesh& mesh, const std::string& file) {
    if (mesh.V.rows() >= std::numeric_limits<int>::max() ||
        mesh.F.rows() >= std::numeric_limits<int>::max() / 3) {
        throw InvalidInput(file + ": mesh too large to write with 32-bit indices");
    }
    if (mesh.V.rows() == 0 || mesh.F.rows() == 0) {
        throw InvalidInput(file + ": refusing to write a mesh without triangles");
    }
}

} // namespace ramus::geometry::io_detail
