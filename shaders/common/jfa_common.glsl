// Shared definitions of the depth-aware JFA (paper Section 3 "Screen-space: V", Section 4.2).
//
// Seed image (R32_UINT): a seed's pixel coordinate packed as x | y << 16, JFA_NO_SEED when the
// pixel holds no seed yet (LAVAPIPE.md: one 32-bit word per tap is the cheapest encoding).
// Key image (R32_SFLOAT), written once by jfa_init.comp, one word that the steps need per pixel
// and per seed:
//   background: 0             (ranks seeds by d_c * d^a, paper 4.2)
//   surface:    +depth        (accepts only seeds with depth > own depth, paper Fig. 6)
//   contour:    -depth        (a seed; -key is the seed's linear view depth)
#ifndef RAMUS_JFA_COMMON_GLSL
#define RAMUS_JFA_COMMON_GLSL

const uint JFA_NO_SEED = 0xffffffffu;
#define JFA_INF uintBitsToFloat(0x7f800000u)

uint jfa_pack(ivec2 p) { return uint(p.x) | (uint(p.y) << 16); }
ivec2 jfa_unpack(uint s) { return ivec2(int(s & 0xffffu), int(s >> 16)); }

#endif
