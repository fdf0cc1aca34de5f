#pragma once
// What the writers share: which fields go out in which order, number formatting.
#include "geometry/mesh/mesh.h"

#include <charconv>
#include <string>
#include <vector>

namespace ramus::geometry::io_detail {

struct OutputField {
    std::string name;              // property / array name as written
    const Eigen::VectorXd* values; // length #V
    bool is_feature;               // written as an unsigned byte where the format allows
};

/// geodesic, u, feature (those present), then, with `extra`, every other field by name (names
/// with whitespace get '_'). Checks lengths; throws InvalidInput naming `file`.
std::vector<OutputField> output_fields(const Mesh& mesh, bool extra, const std::string& file);

/// Feature value as a byte (rounded, clamped to 0..255; NaN gives 0).
std::uint8_t feature_byte(double value);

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
