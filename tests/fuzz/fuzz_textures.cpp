// Block-compressed texture files (DDS with its legacy and DX10 headers, KTX2 with or without
// zstd supercompression), parsed from the bytes as readBlockTexture does (the signature picks
// the container), then every level decoded as readers decode it (ASTC through libastcenc, its
// normal layouts rebuilt) and flipped as the renderer's upload does. meso writes these files and
// reads those of other tools (texconv, nvcompress, toktx); what this target checks is that a
// damaged one is an Error.
#include <meso/io/texture/dds_file.h>
#include <meso/io/texture/ktx2_file.h>
#include <meso/maps/block_compression.h>

#include <cstddef>
#include <cstdint>
#include <span>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::span<const uint8_t> bytes(data, size);
    const meso::Result<meso::BlockTexture> texture = meso::hasKtx2Signature(bytes)
                                                         ? meso::parseKtx2File(bytes, "fuzz.ktx2")
                                                         : meso::parseDdsFile(bytes, "fuzz.dds");
    if (!texture) return 0;
    (void)meso::decodeBlockTexture(*texture, "fuzz"); // decodeBlocks, ASTC's layouts
    for (const meso::BlockImage& level : texture->levels)
        (void)meso::flippedVertically(level, "fuzz");
    return 0;
}
