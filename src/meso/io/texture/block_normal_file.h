// Normal maps into block-compressed files (.dds, .ktx2): the form convert and height2normal
// write when their output names one of those containers.
#pragma once

#include <meso/core/image.h>
#include <meso/core/result.h>
#include <meso/maps/block_compression.h>
#include <meso/maps/normal_map_detect.h>

#include <map>
#include <optional>
#include <string>

namespace meso {

// How a normal map is stored in a block file beyond its format.
struct BlockFileOptions {
    int zstdLevel = 0;                            // .ktx2: zstd supercompression level (0: none)
    Bc7Quality bc7Quality = Bc7Quality::kDefault; // the bc7 encoder's search effort
    bool astcRg = false; // ASTC tangent-space maps: x in R, y in G instead of x in RGB, y in A
};

// Writes unit `normals` (three channels) to `path` as codes c = n/2 + 1/2, block-compressed:
// bc5 (the default) stores x and y of a tangent-space map, bc7 the three codes (object-space
// maps; metadata "encoding" = "rgb8", which its 8-bit palettes hold exactly), ASTC x and y in
// the layout `block` names (tangent space; "encoding" = "xxxy" or "rg") or the three codes
// (object space, "rgb8"). bc4 holds one channel and is a usage error here. Metadata:
// "green" (unless unknown) plus `extra`. Atomic.
Status writeBlockNormalMap(const std::string& path, const Image& normals,
                           std::optional<BlockFormat> format, GreenConvention green,
                           std::map<std::string, std::string> extra = {},
                           const BlockFileOptions& block = {});

// The same from codes c = n/2 + 1/2 in [0, 1] (three channels or more; an rgb8 / rgb16 file's
// values as read): what convert stores when it need not decode the map.
Status writeBlockNormalCodes(const std::string& path, const Image& codes,
                             std::optional<BlockFormat> format, GreenConvention green,
                             std::map<std::string, std::string> extra = {},
                             const BlockFileOptions& block = {});
// The same from an 8-bit PNG's codes (the bytes the Image of the same codes gets).
Status writeBlockNormalCodes(const std::string& path, const CodeImage8& codes,
                             std::optional<BlockFormat> format, GreenConvention green,
                             std::map<std::string, std::string> extra = {},
                             const BlockFileOptions& block = {});

} // namespace meso
