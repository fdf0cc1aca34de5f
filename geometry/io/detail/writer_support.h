#pragma once
// What the writers share: which fields go out in which order, number formatting.
#include "geometry/mesh/mesh.h"

#include <charconv>
#include <string>
#include <vector>

namespace ramus::geometry::io_detail {

/// How a field is stored where the format has types (glTF stores every field as float).
enum class FieldType {
    float32,
    uint8, ///< the feature flags (feature_byte)
    int32, ///< ids (the vessel tree's branch; −1 = none)
};

struct OutputField {
    std::string name;              // property / array name as written
    const Eigen::VectorXd* values; // length #V
    FieldType type;
};

/// geodesic, u, feature, branch, branch_u (those present), then, with `extra`, every other field
/// by name (names with whitespace get '_'). Checks lengths; throws InvalidInput naming `file`.
std::vector<OutputField> output_fields(const Mesh& mesh, bool extra, const std::string& file);

/// Feature value as a byte (rounded, clamped to 0..255; NaN gives 0).
std::uint8_t feature_byte(double value);
/// Id value as an int32 (rounded, clamped; NaN gives −1).
std::int32_t id_int(double value);

/// Shortest text that reads back as exactly `value`.
template <typename T>
void append_number(std::string& out, T value) {
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, result.ptr);
}

/// Throws InvalidInput when the mesh is too large for 32-bit indices or empty.
void check_writable(const Mesh& mesh, const std::string& file);

} // namespace ramus::geometry::io_detail
