#include <meso_support/maps/bc7_references.h>

#include <meso/io/texture/block_texture.h>
#include <meso/io/texture/dds_file.h>
#include <meso/io/image/oiio_backend.h>

#include <meso/maps/bc7_block.h>

#include <epoxy/gl.h>

#include <algorithm>

#include <cmath>
#include <fstream>

namespace meso {

std::vector<uint8_t> bc7CodesByMeso(const BlockImage& blocks) {
    std::vector<uint8_t> codes(size_t(blocks.width) * size_t(blocks.height) * 4);
    const int wide = blocks.blocksWide();
    for (int by = 0; by < blocks.blocksHigh(); ++by)
        for (int bx = 0; bx < wide; ++bx) {
            uint8_t rgba[64];
            bc7::decode(bc7::unpack(&blocks.bytes[(size_t(by) * size_t(wide) + size_t(bx)) * 16]),
                        rgba);
            for (int t = 0; t < 16; ++t) {
                const int x = bx * 4 + t % 4, y = by * 4 + t / 4;
                if (x >= blocks.width || y >= blocks.height) continue;
                for (int c = 0; c < 4; ++c)
                    codes[(size_t(y) * size_t(blocks.width) + size_t(x)) * 4 + size_t(c)] =
                        rgba[4 * t + c];
            }
        }
    return codes;
}

Result<std::vector<uint8_t>> bc7CodesByOpenImageIo(const BlockImage& blocks,
                                                   const std::string& ddsPath) {
    BlockTexture texture;
    texture.format = BlockFormat::kBc7;
    texture.levels = {blocks};
    {
        const std::vector<uint8_t> header = ddsFileHeader(texture);
        std::ofstream out(ddsPath, std::ios::binary);
        out.write(reinterpret_cast<const char*>(header.data()), std::streamsize(header.size()));
        out.write(reinterpret_cast<const char*>(blocks.bytes.data()),
                  std::streamsize(blocks.bytes.size()));
        if (!out) return outputError(ddsPath, "cannot write the DDS file");
    }
    Result<const OiioBackend*> backend = oiioBackend(ddsPath);
    if (!backend) return backend.error();
    Result<LoadedImage> loaded = (*backend)->readImage(ddsPath);
    if (!loaded) return loaded.error();
    const Image& image = loaded->image;
    if (image.width() != blocks.width || image.height() != blocks.height || image.channels() != 4)
        return inputError(ddsPath, "OpenImageIO read " + std::to_string(image.width()) + " x " +
                                       std::to_string(image.height()) + " x " +
                                       std::to_string(image.channels()) +
                                       ", not the level's size in RGBA");
    std::vector<uint8_t> codes(image.values().size());
    for (size_t i = 0; i < codes.size(); ++i)
        codes[i] = uint8_t(std::lround(std::clamp(image.values()[i], 0.0f, 1.0f) * 255.0f));
    return codes;
}

Result<std::vector<uint8_t>> bc7CodesByGl(const BlockImage& blocks) {
    while (glGetError() != GL_NO_ERROR) {
    }
    GLuint id = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &id);
    glTextureStorage2D(id, 1, GL_COMPRESSED_RGBA_BPTC_UNORM, blocks.width, blocks.height);
    glCompressedTextureSubImage2D(id, 0, 0, 0, blocks.width, blocks.height,
                                  GL_COMPRESSED_RGBA_BPTC_UNORM, GLsizei(blocks.bytes.size()),
                                  blocks.bytes.data());
    std::vector<uint8_t> codes(size_t(blocks.width) * size_t(blocks.height) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(id, 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(codes.size()), codes.data());
    const GLenum error = glGetError();
    glDeleteTextures(1, &id);
    if (error != GL_NO_ERROR)
        return inputError("GL_COMPRESSED_RGBA_BPTC_UNORM",
                          "the driver's upload or read-back failed (GL error " +
                              std::to_string(error) + ")");
    return codes;
}

void Bc7Matches::add(const Bc7Matches& other) {
    for (size_t m = 0; m < blocks.size(); ++m)
        blocks[m] += other.blocks[m], exact[m] += other.exact[m];
}

int64_t Bc7Matches::totalBlocks() const {
    int64_t n = 0;
    for (int64_t b : blocks) n += b;
    return n;
}

int64_t Bc7Matches::totalExact() const {
    int64_t n = 0;
    for (int64_t e : exact) n += e;
    return n;
}

Bc7Matches countBc7Matches(const BlockImage& blocks, const std::vector<uint8_t>& ours,
                           const std::vector<uint8_t>& theirs) {
    Bc7Matches m;
    const int wide = blocks.blocksWide();
    for (int by = 0; by < blocks.blocksHigh(); ++by)
        for (int bx = 0; bx < wide; ++bx) {
            const int mode =
                bc7BlockMode(&blocks.bytes[(size_t(by) * size_t(wide) + size_t(bx)) * 16]);
            const size_t slot = mode < 0 ? 8 : size_t(mode);
            bool same = ours.size() == theirs.size();
            for (int t = 0; t < 16 && same; ++t) {
                const int x = bx * 4 + t % 4, y = by * 4 + t / 4;
                if (x >= blocks.width || y >= blocks.height) continue;
                const size_t at = (size_t(y) * size_t(blocks.width) + size_t(x)) * 4;
                for (int c = 0; c < 4; ++c)
                    same = same && ours[at + size_t(c)] == theirs[at + size_t(c)];
            }
            ++m.blocks[slot];
            if (same) ++m.exact[slot];
        }
    return m;
}

} // namespace meso
