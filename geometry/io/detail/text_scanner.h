#pragma once
// Small allocation-free helpers for the text formats (OBJ, OFF, ASCII PLY/STL): line splitting,
// whitespace tokens and locale-independent number parsing with std::from_chars.
#include <charconv>
#include <cstdint>
#include <string_view>
#include <system_error>

namespace ramus::geometry::io_detail {

inline bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

/// Line-by-line reader over a text buffer; lines come without their '\n' / "\r\n".
class LineReader {
public:
    explicit LineReader(std::string_view text) : text_(text) {}
    bool next(std::string_view& line) {
        if (pos_ >= text_.size()) {
            return false;
        }
        const std::size_t end = text_.find('\n', pos_);
        const std::size_t stop = end == std::string_view::npos ? text_.size() : end;
        line = text_.substr(pos_, stop - pos_);
        if (!line.empty() && line.back() == '\r') {
            line.remove_suffix(1);
        }
        pos_ = end == std::string_view::npos ? text_.size() : end + 1; // never past the end
        ++line_number_;
        return true;
    }
    /// 1-based number of the line last returned.
    [[nodiscard]] std::int64_t line_number() const { return line_number_; }
    [[nodiscard]] std::size_t position() const { return pos_; }
    [[nodiscard]] std::size_t remaining_bytes() const {
        return pos_ >= text_.size() ? 0 : text_.size() - pos_;
    }

private:
    std::string_view text_;
    std::size_t pos_ = 0;
    std::int64_t line_number_ = 0;
};

/// Removes and returns the next whitespace-separated token of `s` (empty at the end).
inline std::string_view next_token(std::string_view& s) {
    std::size_t i = 0;
    while (i < s.size() && (is_space(s[i]) || s[i] == '\n')) {
        ++i;
    }
    std::size_t j = i;
    while (j < s.size() && !is_space(s[j]) && s[j] != '\n') {
        ++j;
    }
    const std::string_view token = s.substr(i, j - i);
    s.remove_prefix(j);
    return token;
}

/// Parses a whole token as a double ("nan"/"inf" are accepted here and rejected later by the
/// mesh validation with a clearer message). A leading '+' is allowed.
inline bool parse_double(std::string_view token, double& out) {
    if (!token.empty() && token.front() == '+') {
        token.remove_prefix(1);
    }
    if (token.empty()) {
        return false;
    }
    const auto result = std::from_chars(token.data(), token.data() + token.size(), out);
    return result.ec == std::errc() && result.ptr == token.data() + token.size();
}

/// Parses a whole token as an integer; a leading '+' is allowed.
inline bool parse_int64(std::string_view token, std::int64_t& out) {
    if (!token.empty() && token.front() == '+') {
        token.remove_prefix(1);
    }
    if (token.empty()) {
        return false;
    }
    const auto result = std::from_chars(token.data(), token.data() + token.size(), out);
    return result.ec == std::errc() && result.ptr == token.data() + token.size();
}

/// Parses the integer prefix of a token (for OBJ "12/5/3"), stopping at the first '/'.
inline bool parse_int64_prefix(std::string_view token, std::int64_t& out, std::string_view& rest) {
    const std::size_t slash = token.find('/');
    const std::string_view head = token.substr(0, slash);
    rest = slash == std::string_view::npos ? std::string_view() : token.substr(slash + 1);
    return parse_int64(head, out);
}

inline bool starts_with_keyword(std::string_view line, std::string_view keyword) {
    return line.size() >= keyword.size() && line.substr(0, keyword.size()) == keyword &&
           (line.size() == keyword.size() || is_space(line[keyword.size()]));
}

} // namespace ramus::geometry::io_detail
