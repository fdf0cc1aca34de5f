#pragma once
// Reading and writing fixed-size numbers in either byte order from unaligned memory.
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

namespace ramus::geometry::io_detail {

template <typename T>
T byte_swapped(T value) {
    static_assert(std::is_trivially_copyable_v<T>);
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) {
        const unsigned char t = bytes[i];
        bytes[i] = bytes[sizeof(T) - 1 - i];
        bytes[sizeof(T) - 1 - i] = t;
    }
    std::memcpy(&value, bytes, sizeof(T));
    return value;
}

/// Loads a T stored at `p` in little (big_endian = false) or big endian byte order.
template <typename T>
T load(const unsigned char* p, bool big_endian) {
    T value;
    std::memcpy(&value, p, sizeof(T));
    const bool native_big = std::endian::native == std::endian::big;
    return big_endian != native_big ? byte_swapped(value) : value;
}

/// Appends a T to `out` in the given byte order.
template <typename T>
void store(std::string& out, T value, bool big_endian) {
    const bool native_big = std::endian::native == std::endian::big;
    if (big_endian != native_big) {
        value = byte_swapped(value);
    }
    const auto* bytes = reinterpret_cast<const char*>(&value);
    out.append(bytes, sizeof(T));
}

} // namespace ramus::geometry::io_detail
