// BC1, BC2 and BC3 blocks (Direct3D's BC1–BC3, S3TC's DXT1, DXT3 and DXT5), which meso reads but
// does not write: the colour maps of most game data. A colour block holds two RGB565 endpoints
// and sixteen 2-bit indices; c0 > c1 gives four colours (the two thirds between), otherwise three
// and transparent black (BC1 only: BC2 and BC3 always use four). BC2 adds 4-bit alpha per texel,
// BC3 a BC4 alpha block. Layouts as the Direct3D 11 functional specification states them;
// palette entries are computed exactly (code / 255 after the thirds), which hardware may round
// by one code.
#include <meso/maps/block_compression.h>

#include <cstring>

namespace meso {

namespace {

uint32_t u32le(const uint8_t* p) {
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

// An RGB565 endpoint as 8-bit codes (bit replication, as the specification expands them).
void expand565(uint16_t c, float rgb[3]) {
    const int r = (c >> 11) & 31, g = (c >> 5) & 63, b = c & 31;
    rgb[0] = float((r << 3) | (r >> 2));
    rgb[1] = float((g << 2) | (g >> 4));
    rgb[2] = float((b << 3) | (b >> 2));
}

// Sixteen RGBA texels of a colour block; `fourColours` for BC2 and BC3.
void decodeColourBlock(const uint8_t block[8], bool fourColours, float rgba[64]) {
    const uint16_t c0 = uint16_t(block[0] | block[1] << 8), c1 = uint16_t(block[2] | block[3] << 8);
    float palette[4][4];
    expand565(c0, palette[0]);
    expand565(c1, palette[1]);
    palette[0][3] = palette[1][3] = 255.0f;
    const bool four = fourColours || c0 > c1;
    for (int k = 0; k < 3; ++k) {
        if (four) {
            palette[2][k] = (2 * palette[0][k] + palette[1][k]) / 3;
            palette[3][k] = (palette[0][k] + 2 * palette[1][k]) / 3;
        } else {
            palette[2][k] = (palette[0][k] + palette[1][k]) / 2;
            palette[3][k] = 0.0f;
        }
    }
    palette[2][3] = 255.0f;
    palette[3][3] = four ? 255.0f : 0.0f;
    const uint32_t indices = u32le(block + 4);
    for (int i = 0; i < 16; ++i) {
        const float* p = palette[(indices >> (2 * i)) & 3];
        for (int k = 0; k < 4; ++k) rgba[4 * i + k] = p[k] / 255.0f;
    }
}

} // namespace

void decodeBc1Block(const uint8_t block[8], float rgba[64]) {
    decodeColourBlock(block, false, rgba);
}

void decodeBc2Block(const uint8_t block[16], float rgba[64]) {
    decodeColourBlock(block + 8, true, rgba);
    for (int i = 0; i < 16; ++i) {
        const int alpha = (block[i / 2] >> (4 * (i % 2))) & 15;
        rgba[4 * i + 3] = float(alpha) / 15.0f;
    }
}

void decodeBc3Block(const uint8_t block[16], float rgba[64]) {
    decodeColourBlock(block + 8, true, rgba);
    float alpha[16];
    decodeBc4Block(block, alpha);
    for (int i = 0; i < 16; ++i) rgba[4 * i + 3] = alpha[i];
}

void permuteBc1Rows(uint8_t block[8], const int rowOf[4]) {
    uint8_t rows[4];
    std::memcpy(rows, block + 4, 4); // one byte of four 2-bit indices per texel row
    for (int r = 0; r < 4; ++r) block[4 + rowOf[r]] = rows[r];
}

void permuteBc2AlphaRows(uint8_t block[8], const int rowOf[4]) {
    uint8_t rows[8];
    std::memcpy(rows, block, 8); // two bytes of four 4-bit alphas per texel row
    for (int r = 0; r < 4; ++r)
        block[2 * rowOf[r]] = rows[2 * r], block[2 * rowOf[r] + 1] = rows[2 * r + 1];
}

} // namespace meso
