#include <meso/io/texture/ktx2_file.h>

#include <meso/core/huge_pages.h>

#include <meso/io/image/image_io.h>
#include <meso/io/little_endian.h>

#include <meso/core/check.h>
#include <meso/core/parallel.h>

#include <zstd.h>

#include <algorithm>
#include <cstring>
#include <numeric>
#include <optional>

namespace meso {

namespace {

constexpr uint8_t kIdentifier[12] = {0xAB, 'K',  'T',  'X',  ' ',  '2',
                                     '0',  0xBB, '\r', '\n', 0x1A, '\n'};
constexpr size_t kHeaderBytes = 12 + 9 * 4 + 4 * 4 + 2 * 8; // identifier, header, index: 80

constexpr uint32_t kSchemeZstd = 2;  // supercompressionScheme: Zstandard, each level on its own
constexpr uint32_t kModelAstc = 162; // KHR_DF_MODEL_ASTC

struct VkFormat {
    uint32_t vk;
    BlockFormat format;
    bool srgb;
    uint32_t colorModel; // Khronos Data Format: KHR_DF_MODEL_BC1A .. BC7, ASTC
};
constexpr VkFormat kVkFormats[] = {
    {139, BlockFormat::kBc4, false, 131},
    {141, BlockFormat::kBc5, false, 132},
    {145, BlockFormat::kBc7, false, 134},
    {146, BlockFormat::kBc7, true, 134},
    // KHR_DF_MODEL_BC1A / BC2 / BC3: meso writes the RGBA forms of BC1 (133, 134) and BC3; it
    // reads the RGB forms of BC1 (131, 132) and BC2 as well.
    {133, BlockFormat::kBc1, false, 128},
    {134, BlockFormat::kBc1, true, 128},
    {131, BlockFormat::kBc1, false, 128},
    {132, BlockFormat::kBc1, true, 128},
    {135, BlockFormat::kBc2, false, 129},
    {136, BlockFormat::kBc2, true, 129},
    {137, BlockFormat::kBc3, false, 130},
    {138, BlockFormat::kBc3, true, 130},
    // KHR_DF_MODEL_BC6H: VK_FORMAT_BC6H_UFLOAT_BLOCK, BC6H_SFLOAT_BLOCK.
    {143, BlockFormat::kBc6h, false, 133},
    {144, BlockFormat::kBc6hSigned, false, 133},
};

// VK_FORMAT_ASTC_<W>x<H>_UNORM_BLOCK = 157 + 2i and _SRGB_BLOCK = 158 + 2i, i in BlockFormat's
// order of ASTC sizes (4x4, 5x4, 5x5, ..., 12x12).
constexpr uint32_t kVkAstcFirst = 157, kVkAstcLast = 184;

std::optional<VkFormat> findVkFormat(uint32_t vk) {
    if (vk >= kVkAstcFirst && vk <= kVkAstcLast)
        return VkFormat{vk, BlockFormat(int(BlockFormat::kAstc4x4) + int(vk - kVkAstcFirst) / 2),
                        (vk - kVkAstcFirst) % 2 == 1, kModelAstc};
    const auto known = std::find_if(std::begin(kVkFormats), std::end(kVkFormats),
                                    [&](auto& f) { return f.vk == vk; });
    if (known == std::end(kVkFormats)) return std::nullopt;
    return *known;
}

bool storesSrgb(const BlockTexture& texture) {
    return texture.srgb && (hasSrgbVariant(texture.format) || isAstc(texture.format));
}

std::string vkName(uint32_t vk) {
    if (vk >= 131 && vk <= 134) return "BC1";
    if (vk == 135 || vk == 136) return "BC2";
    if (vk == 137 || vk == 138) return "BC3";
    if (vk == 140) return "BC4_SNORM";
    if (vk == 142) return "BC5_SNORM";
    if (vk >= 157 && vk <= 184) return "ASTC";
    if (vk >= 1000066000 && vk <= 1000066013) return "ASTC HDR";
    if (vk >= 147 && vk <= 156) return "ETC2/EAC";
    return "";
}

// The basic data format descriptor block (Khronos Data Format Specification 1.3, section 5):
// one sample per 64-bit channel group, as the specification's BCn descriptors list them: bc4 R;
// bc5 R then G; bc1 one colour sample with alpha present (channel 1); bc3 its alpha block
// (channel 15) then its colour block (channel 0); bc6h and bc7 one 128-bit colour sample,
// bc6h's qualified float (and signed for BC6H_SFLOAT), its bounds as float bits (0 or -1 to 1);
// ASTC one 128-bit KHR_DF_CHANNEL_ASTC_DATA sample. The same with or without supercompression:
// it describes the levels once inflated (bytesPlane0 stays the block size, as KTX 2.0 says).
std::vector<uint8_t> dataFormatDescriptor(const VkFormat& vk) {
    struct Sample {
        uint32_t offset, bits, channel, lower, upper;
    };
    std::vector<Sample> samples;
    switch (vk.format) {
    case BlockFormat::kBc5: samples = {{0, 64, 0, 0, ~0u}, {64, 64, 1, 0, ~0u}}; break;
    case BlockFormat::kBc1: samples = {{0, 64, vk.vk >= 133 ? 1u : 0u, 0, ~0u}}; break;
    case BlockFormat::kBc2:
    case BlockFormat::kBc3: samples = {{0, 64, 15, 0, ~0u}, {64, 64, 0, 0, ~0u}}; break;
    case BlockFormat::kBc6h: samples = {{0, 128, 0x80, 0, 0x3F800000u}}; break;
    case BlockFormat::kBc6hSigned: samples = {{0, 128, 0xC0, 0xBF800000u, 0x3F800000u}}; break;
    case BlockFormat::kBc4: samples = {{0, 64, 0, 0, ~0u}}; break;
    default: samples = {{0, 128, 0, 0, ~0u}}; break; // bc7, and ASTC's data channel (0)
    }
    const uint32_t blockSize = 24 + 16 * uint32_t(samples.size());
    const BlockFormatInfo& info = blockFormatInfo(vk.format);
    std::vector<uint8_t> dfd;
    putU32(dfd, 4 + blockSize);                            // dfdTotalSize
    putU32(dfd, 0);                                        // vendor Khronos, descriptor type basic
    putU32(dfd, 2u | blockSize << 16);                     // version 1.3, block size
    const uint32_t transfer = vk.srgb ? 2 : 1;             // KHR_DF_TRANSFER_SRGB / LINEAR
    putU32(dfd, vk.colorModel | 1u << 8 | transfer << 16); // primaries BT.709, straight alpha
    // W × H × 1 × 1 texel block (value − 1)
    putU32(dfd, uint32_t(info.blockWidth - 1) | uint32_t(info.blockHeight - 1) << 8);
    putU32(dfd, uint32_t(info.bytesPerBlock)); // bytesPlane0
    putU32(dfd, 0);
    for (const Sample& s : samples) {
        // Bit offset, bit length − 1, channel with its qualifiers (float 0x80, signed 0x40).
        putU32(dfd, s.offset | (s.bits - 1) << 16 | s.channel << 24);
        putU32(dfd, 0); // sample position
        putU32(dfd, s.lower);
        putU32(dfd, s.upper);
    }
    return dfd;
}

// The descriptor at `offset` against the one meso writes for `vk`: the fields that say what the
// blocks are (model, transfer, block size, bytes a block, samples); an empty string when they
// agree. bytesPlane0 may be 0 in a supercompressed file (older writers left it unsized).
std::string dfdMismatch(std::span<const uint8_t> bytes, size_t offset, size_t length,
                        const VkFormat& vk, bool supercompressed) {
    const std::vector<uint8_t> expected = dataFormatDescriptor(vk);
    if (length < 28 || getU32(bytes, offset) != length || length > bytes.size() - offset)
        return "its size fields disagree";
    if (getU32(bytes, offset + 4) != 0) return "its first block is not the Khronos basic block";
    const uint32_t blockSize = getU32(bytes, offset + 8) >> 16;
    if (blockSize < 24 || 4 + size_t(blockSize) > length) return "its block size is wrong";
    const uint32_t model = getU32(bytes, offset + 12) & 0xFF;
    const uint32_t transfer = getU32(bytes, offset + 12) >> 16 & 0xFF;
    if (model != vk.colorModel)
        return "colour model " + std::to_string(model) + ", the format needs " +
               std::to_string(vk.colorModel);
    if (transfer != (vk.srgb ? 2u : 1u))
        return "transfer function " + std::to_string(transfer) + ", the format is " +
               (vk.srgb ? "sRGB (2)" : "linear (1)");
    const uint32_t dims = getU32(bytes, offset + 16);
    if (dims != getU32(expected, 16))
        return "texel block " + std::to_string((dims & 0xFF) + 1) + " x " +
               std::to_string((dims >> 8 & 0xFF) + 1) + ", the format's is " +
               std::to_string(blockFormatInfo(vk.format).blockWidth) + " x " +
               std::to_string(blockFormatInfo(vk.format).blockHeight);
    const uint32_t plane0 = getU32(bytes, offset + 20) & 0xFF;
    if (plane0 != (getU32(expected, 20) & 0xFF) && !(supercompressed && plane0 == 0))
        return "bytesPlane0 " + std::to_string(plane0) + ", a block holds " +
               std::to_string(blockFormatInfo(vk.format).bytesPerBlock);
    return {};
}

size_t levelAlignment(BlockFormat format, bool supercompressed) {
    return supercompressed ? 1 : std::lcm(size_t(blockFormatInfo(format).bytesPerBlock), 4);
}

void putKeyValue(std::vector<uint8_t>& out, const std::string& key, const std::string& value) {
    putU32(out, uint32_t(key.size() + 1 + value.size() + 1));
    out.insert(out.end(), key.begin(), key.end());
    out.push_back(0);
    out.insert(out.end(), value.begin(), value.end());
    out.push_back(0);
    padTo(out, 4);
}

} // namespace

bool hasKtx2Signature(std::span<const uint8_t> bytes) {
    return bytes.size() >= 12 && std::memcmp(bytes.data(), kIdentifier, 12) == 0;
}

std::vector<uint8_t> ktx2FileBytes(const BlockTexture& texture) {
    const VkFormat vk =
        isAstc(texture.format)
            ? *findVkFormat(kVkAstcFirst +
                            2 * uint32_t(int(texture.format) - int(BlockFormat::kAstc4x4)) +
                            (storesSrgb(texture) ? 1 : 0))
            : *std::find_if(std::begin(kVkFormats), std::end(kVkFormats), [&](auto& f) {
                  return f.format == texture.format && f.srgb == storesSrgb(texture);
              });
    // Supercompressed levels, each a zstd frame of its own (compressed in parallel: one level
    // depends on no other, so the bytes do not depend on the thread count).
    const bool zstd = texture.zstdLevel > 0;
    std::vector<std::vector<uint8_t>> packed(zstd ? texture.levels.size() : 0);
    parallelFor(packed.size(), 1, [&](size_t begin, size_t end) {
        for (size_t l = begin; l < end; ++l) {
            const std::vector<uint8_t>& raw = texture.levels[l].bytes;
            packed[l].resize(ZSTD_compressBound(raw.size()));
            const size_t size = ZSTD_compress(packed[l].data(), packed[l].size(), raw.data(),
                                              raw.size(), texture.zstdLevel);
            MESO_CHECK(!ZSTD_isError(size), ZSTD_getErrorName(size));
            packed[l].resize(size);
        }
    });
    const BlockImage& base = texture.levels.at(0);
    const size_t levels = texture.levels.size();
    const std::vector<uint8_t> dfd = dataFormatDescriptor(vk);
    std::map<std::string, std::string> keys = {{"KTXorientation", "rd"},
                                               {"KTXwriter", "meso " MESO_VERSION}};
    for (const auto& [key, value] : texture.metadata) keys["meso:" + key] = value;
    std::vector<uint8_t> kvd;
    for (const auto& [key, value] : keys) putKeyValue(kvd, key, value); // std::map: sorted

    const size_t alignment = levelAlignment(texture.format, zstd);
    size_t total = kHeaderBytes + 24 * levels + dfd.size() + kvd.size();
    for (size_t l = 0; l < levels; ++l)
        total += (zstd ? packed[l] : texture.levels[l].bytes).size() + alignment;
    std::vector<uint8_t> out;
    reserveHugePages(out, total); // one fresh buffer of megabytes: see huge_pages.h
    out.assign(kIdentifier, kIdentifier + 12);
    putU32(out, vk.vk);
    putU32(out, 1); // typeSize: 1 for block-compressed formats
    putU32(out, uint32_t(base.width));
    putU32(out, uint32_t(base.height));
    putU32(out, 0); // pixelDepth
    putU32(out, 0); // layerCount: not an array
    putU32(out, 1); // faceCount
    putU32(out, uint32_t(levels));
    putU32(out, zstd ? kSchemeZstd : 0);
    const size_t dfdOffset = kHeaderBytes + 24 * levels;
    const size_t kvdOffset = dfdOffset + dfd.size();
    putU32(out, uint32_t(dfdOffset));
    putU32(out, uint32_t(dfd.size()));
    putU32(out, uint32_t(kvdOffset));
    putU32(out, uint32_t(kvd.size()));
    putU64(out, 0); // no supercompression global data
    putU64(out, 0);
    const size_t indexOffset = out.size();
    out.resize(out.size() + 24 * levels);
    out.insert(out.end(), dfd.begin(), dfd.end());
    out.insert(out.end(), kvd.begin(), kvd.end());
    // Levels smallest first, each aligned to lcm(block size, 4) (1 when supercompressed).
    for (size_t l = levels; l-- > 0;) {
        padTo(out, alignment);
        const std::vector<uint8_t>& bytes = zstd ? packed[l] : texture.levels[l].bytes;
        setU64(out, indexOffset + 24 * l, out.size());
        setU64(out, indexOffset + 24 * l + 8, bytes.size());
        setU64(out, indexOffset + 24 * l + 16, texture.levels[l].bytes.size());
        out.insert(out.end(), bytes.begin(), bytes.end());
    }
    return out;
}

Result<BlockTexture> parseKtx2File(std::span<const uint8_t> bytes, const std::string& path) {
    if (!hasKtx2Signature(bytes)) return inputError(path, "not a KTX2 file (no KTX 20 identifier)");
    if (bytes.size() < kHeaderBytes) return inputError(path, "truncated KTX2 header");
    const uint32_t vkFormat = getU32(bytes, 12);
    const std::optional<VkFormat> known = findVkFormat(vkFormat);
    if (!known) {
        const std::string name = vkName(vkFormat);
        return inputError(path, "unsupported KTX2 vkFormat " + std::to_string(vkFormat) +
                                    (name.empty() ? "" : " (" + name + ")") +
                                    " (meso reads BC1–BC7 and LDR ASTC blocks)");
    }
    const uint32_t width = getU32(bytes, 20), height = getU32(bytes, 24);
    if (getU32(bytes, 28) != 0) return inputError(path, "KTX2 volume textures are not supported");
    if (getU32(bytes, 32) > 1) return inputError(path, "KTX2 texture arrays are not supported");
    if (getU32(bytes, 36) != 1) return inputError(path, "KTX2 cube maps are not supported");
    const uint32_t scheme = getU32(bytes, 44);
    if (scheme != 0 && scheme != kSchemeZstd)
        return inputError(path, "KTX2 supercompression scheme " + std::to_string(scheme) +
                                    (scheme == 1   ? " (BasisLZ)"
                                     : scheme == 3 ? " (ZLIB)"
                                                   : "") +
                                    " is not supported (meso reads none and Zstandard)");
    const bool zstd = scheme == kSchemeZstd;
    if (getU64(bytes, 72) != 0)
        return inputError(path, "KTX2 supercompression global data where the scheme has none");
    if (width < 1 || height < 1 || width > uint32_t(kMaxImageSide) ||
        height > uint32_t(kMaxImageSide))
        return inputError(path, "KTX2 size " + std::to_string(width) + " x " +
                                    std::to_string(height) + " is outside 1 .. " +
                                    std::to_string(kMaxImageSide));
    const uint32_t stated = getU32(bytes, 40);
    const int levelCount = int(std::max<uint32_t>(1, std::min<uint32_t>(stated, 64)));
    if (levelCount > maxMipLevels(int(width), int(height)))
        return inputError(path, "KTX2 states " + std::to_string(stated) + " mip levels; a " +
                                    std::to_string(width) + " x " + std::to_string(height) +
                                    " texture has at most " +
                                    std::to_string(maxMipLevels(int(width), int(height))));
    if (bytes.size() < kHeaderBytes + 24 * size_t(levelCount))
        return inputError(path, "truncated KTX2 level index");
    // The data format descriptor must say what vkFormat says.
    const uint64_t dfdOffset = getU32(bytes, 48), dfdLength = getU32(bytes, 52);
    if (dfdOffset + dfdLength > bytes.size() || dfdLength == 0)
        return inputError(path, "truncated KTX2 data format descriptor");
    if (const std::string why =
            dfdMismatch(bytes, size_t(dfdOffset), size_t(dfdLength), *known, zstd);
        !why.empty())
        return inputError(path, "KTX2 data format descriptor does not match vkFormat " +
                                    std::to_string(vkFormat) + ": " + why);
    const size_t alignment = levelAlignment(known->format, zstd);
    BlockTexture texture;
    texture.format = known->format;
    texture.srgb = known->srgb;
    texture.supercompression = zstd ? "zstd" : "";
    texture.opaqueBc1 = known->vk == 131 || known->vk == 132; // VK_FORMAT_BC1_RGB_*
    for (int l = 0; l < levelCount; ++l) {
        BlockImage level;
        level.format = texture.format;
        level.width = std::max(1, int(width) >> l);
        level.height = std::max(1, int(height) >> l);
        const size_t entry = kHeaderBytes + 24 * size_t(l);
        const uint64_t offset = getU64(bytes, entry), length = getU64(bytes, entry + 8);
        const uint64_t inflated = getU64(bytes, entry + 16);
        const size_t size = blockLevelBytes(texture.format, level.width, level.height);
        if (inflated != size || (!zstd && length != size))
            return inputError(
                path, "mip level " + std::to_string(l) + " holds " +
                          std::to_string(zstd ? inflated : length) + " bytes" +
                          (zstd || length == inflated ? ""
                                                      : " (its uncompressedByteLength says " +
                                                            std::to_string(inflated) + ")") +
                          "; " + std::to_string(level.width) + " x " +
                          std::to_string(level.height) + " needs " + std::to_string(size));
        if (offset > bytes.size() || bytes.size() - offset < length)
            return inputError(path, "truncated mip level " + std::to_string(l) + " (needs " +
                                        std::to_string(length) + " bytes at offset " +
                                        std::to_string(offset) + ", the file has " +
                                        std::to_string(bytes.size()) + ")");
        if (offset % alignment != 0)
            return inputError(path, "mip level " + std::to_string(l) + " at offset " +
                                        std::to_string(offset) + " is not aligned to " +
                                        std::to_string(alignment) + " bytes");
        if (zstd) {
            level.bytes.resize(size);
            const size_t got =
                ZSTD_decompress(level.bytes.data(), size, bytes.data() + offset, size_t(length));
            if (ZSTD_isError(got) || got != size)
                return inputError(path, "mip level " + std::to_string(l) + ": zstd data " +
                                            (ZSTD_isError(got)
                                                 ? std::string("damaged or truncated (") +
                                                       ZSTD_getErrorName(got) + ")"
                                                 : "inflates to " + std::to_string(got) +
                                                       " bytes, not " + std::to_string(size)));
        } else {
            level.bytes.assign(bytes.begin() + std::ptrdiff_t(offset),
                               bytes.begin() + std::ptrdiff_t(offset + length));
        }
        texture.levels.push_back(std::move(level));
    }
    // Key/value data: keep meso's entries.
    const uint64_t kvdOffset = getU32(bytes, 56), kvdLength = getU32(bytes, 60);
    if (kvdOffset + kvdLength > bytes.size())
        return inputError(path, "truncated KTX2 key/value data");
    for (uint64_t at = kvdOffset; at + 4 <= kvdOffset + kvdLength;) {
        const uint32_t length = getU32(bytes, size_t(at));
        if (length == 0 || at + 4 + length > kvdOffset + kvdLength)
            return inputError(path, "invalid KTX2 key/value entry", "byte " + std::to_string(at));
        const char* entry = reinterpret_cast<const char*>(bytes.data() + at + 4);
        const std::string pair(entry, length);
        const size_t nul = pair.find('\0');
        if (nul != std::string::npos && pair.rfind("meso:", 0) == 0) {
            std::string value = pair.substr(nul + 1);
            while (!value.empty() && value.back() == '\0') value.pop_back();
            texture.metadata[pair.substr(5, nul - 5)] = value;
        }
        at += 4 + (uint64_t(length) + 3) / 4 * 4;
    }
    texture.metadata["format"] = blockFormatInfo(texture.format).name;
    return texture;
}

} // namespace meso
