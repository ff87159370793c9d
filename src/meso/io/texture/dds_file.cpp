#include <meso/io/texture/dds_file.h>

#include <meso/io/image/image_io.h>
#include <meso/io/little_endian.h>

#include <algorithm>
#include <cstring>

namespace meso {

namespace {

constexpr uint32_t kMagic = 0x20534444; // "DDS "
constexpr uint32_t fourCc(const char (&s)[5]) {
    return uint32_t(uint8_t(s[0])) | uint32_t(uint8_t(s[1])) << 8 | uint32_t(uint8_t(s[2])) << 16 |
           uint32_t(uint8_t(s[3])) << 24;
}

// Header flags and caps (Microsoft's DDS_HEADER documentation).
constexpr uint32_t kDdsdCaps = 0x1, kDdsdHeight = 0x2, kDdsdWidth = 0x4, kDdsdPixelFormat = 0x1000,
                   kDdsdMipMapCount = 0x20000, kDdsdLinearSize = 0x80000;
constexpr uint32_t kDdpfFourCc = 0x4;
constexpr uint32_t kCapsComplex = 0x8, kCapsTexture = 0x1000, kCapsMipMap = 0x400000;
constexpr uint32_t kCaps2Cubemap = 0x200, kCaps2Volume = 0x200000;
constexpr uint32_t kDimensionTexture2d = 3;
constexpr uint32_t kMiscTextureCube = 0x4;

// Offsets from the start of the file (magic included).
constexpr size_t kHeaderEnd = 4 + 124, kDx10End = kHeaderEnd + 20;
constexpr size_t kHeight = 12, kWidth = 16, kMipCount = 28, kReserved1 = 32, kPixelFormat = 76,
                 kCaps2 = 112;

// meso's mark in dwReserved1: "MESO", version, green (0 unknown, 1 gl, 2 dx), content
// (0 data, 1 tangent-space normal x, y with z rebuilt).
constexpr uint32_t kMesoMark = 0x4F53454D; // "MESO"

struct DxgiFormat {
    uint32_t dxgi;
    BlockFormat format;
    bool srgb;
};
constexpr DxgiFormat kDxgiFormats[] = {
    {80, BlockFormat::kBc4, false},  {83, BlockFormat::kBc5, false},
    {98, BlockFormat::kBc7, false},  {99, BlockFormat::kBc7, true},
    {71, BlockFormat::kBc1, false},  {72, BlockFormat::kBc1, true},
    {74, BlockFormat::kBc2, false},  {75, BlockFormat::kBc2, true},
    {77, BlockFormat::kBc3, false},  {78, BlockFormat::kBc3, true},
    {95, BlockFormat::kBc6h, false}, {96, BlockFormat::kBc6hSigned, false},
};

std::string dxgiName(uint32_t dxgi) {
    switch (dxgi) {
    case 70:
    case 71:
    case 72: return "BC1";
    case 73:
    case 74:
    case 75: return "BC2";
    case 76:
    case 77:
    case 78: return "BC3";
    case 81: return "BC4_SNORM";
    case 84: return "BC5_SNORM";
    case 94: return "BC6H_TYPELESS";
    case 97: return "BC7_TYPELESS";
    default: return "";
    }
}

} // namespace

bool hasDdsSignature(std::span<const uint8_t> bytes) {
    return bytes.size() >= 4 && getU32(bytes, 0) == kMagic;
}

std::vector<uint8_t> ddsFileHeader(const BlockTexture& texture) {
    const BlockImage& base = texture.levels.at(0);
    const bool chain = texture.levels.size() > 1;
    std::vector<uint8_t> out;
    out.reserve(kDx10End);
    putU32(out, kMagic);
    putU32(out, 124);
    putU32(out, kDdsdCaps | kDdsdHeight | kDdsdWidth | kDdsdPixelFormat | kDdsdLinearSize |
                    (chain ? kDdsdMipMapCount : 0));
    putU32(out, uint32_t(base.height));
    putU32(out, uint32_t(base.width));
    putU32(out, uint32_t(base.bytes.size())); // linear size of level 0
    putU32(out, 0);                           // depth
    putU32(out, uint32_t(texture.levels.size()));
    const auto green = texture.metadata.find("green");
    const auto encoding = texture.metadata.find("encoding");
    const uint32_t mark[11] = {kMesoMark, 1,
                               green == texture.metadata.end()                              ? 0u
                               : green->second == "gl" || green->second.rfind("+y", 0) == 0 ? 1u
                               : green->second == "dx" || green->second.rfind("-y", 0) == 0 ? 2u
                                                                                            : 0u,
                               encoding != texture.metadata.end() && encoding->second == "rg" ? 1u
                                                                                              : 0u};
    for (uint32_t word : mark) putU32(out, word);
    putU32(out, 32); // DDS_PIXELFORMAT
    putU32(out, kDdpfFourCc);
    // BC1 and BC3 without sRGB in the legacy DXT1 / DXT5 form, as DirectXTex writes them where
    // they can be: readers without the DX10 header (OpenImageIO 2.4, older engines) read them.
    const bool legacy = !texture.srgb && (texture.format == BlockFormat::kBc1 ||
                                          texture.format == BlockFormat::kBc3);
    putU32(out, !legacy                               ? fourCc("DX10")
                : texture.format == BlockFormat::kBc1 ? fourCc("DXT1")
                                                      : fourCc("DXT5"));
    for (int i = 0; i < 5; ++i) putU32(out, 0); // bit count and masks
    putU32(out, kCapsTexture | (chain ? kCapsComplex | kCapsMipMap : 0));
    for (int i = 0; i < 4; ++i) putU32(out, 0); // caps2, caps3, caps4, reserved2
    if (legacy) return out;
    const auto dxgi = std::find_if(std::begin(kDxgiFormats), std::end(kDxgiFormats), [&](auto& f) {
        return f.format == texture.format && f.srgb == (texture.srgb && hasSrgbVariant(f.format));
    });
    putU32(out, dxgi->dxgi);
    putU32(out, kDimensionTexture2d);
    putU32(out, 0); // misc flags
    putU32(out, 1); // array size
    const bool alpha = texture.format == BlockFormat::kBc7 || texture.format == BlockFormat::kBc1 ||
                       texture.format == BlockFormat::kBc3;
    putU32(out, alpha ? 1u : 0u); // alpha mode: straight for colour with alpha
    return out;
}

Result<BlockTexture> parseDdsFile(std::span<const uint8_t> bytes, const std::string& path) {
    if (!hasDdsSignature(bytes)) return inputError(path, "not a DDS file (no 'DDS ' signature)");
    if (bytes.size() < kHeaderEnd) return inputError(path, "truncated DDS header");
    if (getU32(bytes, 4) != 124 || getU32(bytes, kPixelFormat) != 32)
        return inputError(path, "invalid DDS header (header or pixel format size)");
    const int height = int(std::min<uint32_t>(getU32(bytes, kHeight), 1u << 30));
    const int width = int(std::min<uint32_t>(getU32(bytes, kWidth), 1u << 30));
    const uint32_t pfFlags = getU32(bytes, kPixelFormat + 4);
    const uint32_t code = getU32(bytes, kPixelFormat + 8);
    if (getU32(bytes, kCaps2) & (kCaps2Cubemap | kCaps2Volume))
        return inputError(path, "DDS cube maps and volume textures are not supported");
    BlockTexture texture;
    size_t dataStart = kHeaderEnd;
    if (!(pfFlags & kDdpfFourCc))
        return inputError(path, "uncompressed DDS pixel formats are not supported (meso reads "
                                "BC1–BC7)");
    if (code == fourCc("DX10")) {
        if (bytes.size() < kDx10End) return inputError(path, "truncated DDS DX10 header");
        const uint32_t dxgi = getU32(bytes, kHeaderEnd);
        const auto known = std::find_if(std::begin(kDxgiFormats), std::end(kDxgiFormats),
                                        [&](auto& f) { return f.dxgi == dxgi; });
        if (known == std::end(kDxgiFormats)) {
            const std::string name = dxgiName(dxgi);
            return inputError(path, "unsupported DXGI format " + std::to_string(dxgi) +
                                        (name.empty() ? "" : " (" + name + ")") +
                                        " (meso reads BC1–BC7)");
        }
        if (getU32(bytes, kHeaderEnd + 4) != kDimensionTexture2d)
            return inputError(path, "DDS resource is not a 2D texture");
        if (getU32(bytes, kHeaderEnd + 8) & kMiscTextureCube)
            return inputError(path, "DDS cube maps are not supported");
        if (getU32(bytes, kHeaderEnd + 12) > 1)
            return inputError(path, "DDS texture arrays are not supported");
        texture.format = known->format;
        texture.srgb = known->srgb;
        dataStart = kDx10End;
    } else if (code == fourCc("ATI1") || code == fourCc("BC4U")) {
        texture.format = BlockFormat::kBc4;
    } else if (code == fourCc("ATI2") || code == fourCc("BC5U")) {
        texture.format = BlockFormat::kBc5;
    } else if (code == fourCc("DXT1")) {
        texture.format = BlockFormat::kBc1;
    } else if (code == fourCc("DXT2") || code == fourCc("DXT3")) {
        texture.format = BlockFormat::kBc2;
    } else if (code == fourCc("DXT4") || code == fourCc("DXT5")) {
        texture.format = BlockFormat::kBc3;
    } else {
        std::string name(4, ' ');
        for (int i = 0; i < 4; ++i) {
            const char c = char(code >> (8 * i));
            name[size_t(i)] = c >= 32 && c < 127 ? c : '?';
        }
        return inputError(path, "unsupported DDS FourCC '" + name +
                                    "' (meso reads BC1–BC7: DXT1, DXT3, DXT5, ATI1, BC4U, ATI2, "
                                    "BC5U, DX10)");
    }
    if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
        return inputError(path, "DDS size " + std::to_string(width) + " x " +
                                    std::to_string(height) + " is outside 1 .. " +
                                    std::to_string(kMaxImageSide));
    const uint32_t flags = getU32(bytes, 8);
    const uint32_t stated = getU32(bytes, kMipCount);
    const int levelCount =
        (flags & kDdsdMipMapCount) && stated > 0 ? int(std::min<uint32_t>(stated, 64)) : 1;
    if (levelCount > maxMipLevels(width, height))
        return inputError(path, "DDS states " + std::to_string(stated) + " mip levels; a " +
                                    std::to_string(width) + " x " + std::to_string(height) +
                                    " texture has at most " +
                                    std::to_string(maxMipLevels(width, height)));
    size_t offset = dataStart;
    for (int l = 0; l < levelCount; ++l) {
        BlockImage level;
        level.format = texture.format;
        level.width = std::max(1, width >> l);
        level.height = std::max(1, height >> l);
        const size_t size = blockLevelBytes(texture.format, level.width, level.height);
        if (offset + size > bytes.size())
            return inputError(
                path, "truncated mip level " + std::to_string(l) + " (needs " +
                          std::to_string(size) + " bytes, " +
                          std::to_string(bytes.size() - std::min(offset, bytes.size())) + " left)");
        level.bytes.assign(bytes.begin() + std::ptrdiff_t(offset),
                           bytes.begin() + std::ptrdiff_t(offset + size));
        offset += size;
        texture.levels.push_back(std::move(level));
    }
    if (getU32(bytes, kReserved1) == kMesoMark && getU32(bytes, kReserved1 + 4) == 1) {
        const uint32_t green = getU32(bytes, kReserved1 + 8);
        if (green == 1) texture.metadata["green"] = "gl";
        if (green == 2) texture.metadata["green"] = "dx";
        if (getU32(bytes, kReserved1 + 12) == 1) texture.metadata["encoding"] = "rg";
    }
    texture.metadata["format"] = blockFormatInfo(texture.format).name;
    return texture;
}

} // namespace meso
