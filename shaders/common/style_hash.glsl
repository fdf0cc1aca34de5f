// Integer hashing for the illustrative styles (hatching bins, stipple cells): a 32-bit
// avalanche mix (multiply-xorshift), deterministic on every device. style_hash01 maps to [0, 1).
#ifndef RAMUS_STYLE_HASH_GLSL
#define RAMUS_STYLE_HASH_GLSL

uint style_hash(uint x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

/// r in [0, 1) from an integer key, a seed and a stream index (paper 4.3: r_ij for bin b_i).
float style_hash01(int key, uint seed, uint stream) {
    const uint h = style_hash(uint(key) ^ style_hash(seed * 0x9e3779b9u + stream * 0x85ebca6bu));
    return float(h >> 8) * (1.0 / 16777216.0);
}

#endif
