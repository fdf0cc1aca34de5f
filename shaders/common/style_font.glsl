// The project's own 3x5 bitmap font for the scalar legend's numbers (digits, '.', '-', 'E', '+').
// A glyph is 15 bits, rows top to bottom, 3 bits per row with the leftmost pixel in the highest
// bit. Codes (passes/composite_pass.h legend_label_codes): 0-9 digits, 10 '.', 11 '-', 12 'E',
// 13 '+', 15 none. Text is drawn in cells of 4x6 font pixels (one pixel of spacing), each font
// pixel scale x scale screen pixels.
#ifndef RAMUS_STYLE_FONT_GLSL
#define RAMUS_STYLE_FONT_GLSL

const uint STYLE_FONT[14] = uint[14](
    0x7B6Fu, // 0: 111 101 101 101 111
    0x2C97u, // 1: 010 110 010 010 111
    0x73E7u, // 2: 111 001 111 100 111
    0x73CFu, // 3: 111 001 111 001 111
    0x5BC9u, // 4: 101 101 111 001 001
    0x79CFu, // 5: 111 100 111 001 111
    0x79EFu, // 6: 111 100 111 101 111
    0x7249u, // 7: 111 001 001 001 001
    0x7BEFu, // 8: 111 101 111 101 111
    0x7BCFu, // 9: 111 101 111 001 111
    0x0002u, // .: 000 000 000 000 010
    0x01C0u, // -: 000 000 111 000 000
    0x79E7u, // E: 111 100 111 100 111
    0x05D0u  // +: 000 010 111 010 000
);

/// Whether font pixel (x, y) (x in 0..2 from the left, y in 0..4 from the top) of code c is set.
bool style_glyph_bit(uint c, int x, int y) {
    if (c > 13u || x < 0 || x > 2 || y < 0 || y > 4) {
        return false;
    }
    return ((STYLE_FONT[c] >> uint(14 - (3 * y + x))) & 1u) != 0u;
}

/// Coverage of a text of up to 8 codes packed 4 bits each (first character in the lowest bits,
/// 15 ends it) whose cell grid starts at `origin` (top-left, screen pixels).
bool style_text(uint text, ivec2 p, ivec2 origin, int scale) {
    const ivec2 q = (p - origin);
    if (q.x < 0 || q.y < 0) {
        return false;
    }
    const ivec2 f = q / scale;
    const int cell = f.x / 4;
    if (cell >= 8 || f.y >= 5) {
        return false;
    }
    const uint c = (text >> uint(4 * cell)) & 15u;
    return style_glyph_bit(c, f.x - 4 * cell, f.y);
}

/// Number of characters of a packed text.
int style_text_length(uint text) {
    int n = 0;
    while (n < 8 && ((text >> uint(4 * n)) & 15u) != 15u) {
        ++n;
    }
    return n;
}

#endif
