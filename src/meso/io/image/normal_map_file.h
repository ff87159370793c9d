// Normal maps as files: which encoding and green convention a file holds (from the "meso:"
// metadata meso writes, else from its shape), which file formats can hold an encoding exactly,
// and writing with that metadata. Shared by height2normal, normal2height, convert and the baker.
#pragma once

#include <meso/core/result.h>
#include <meso/io/image/image_io.h>
#include <meso/maps/encoding.h>
#include <meso/maps/normal_map_detect.h>

#include <map>
#include <string>

namespace meso {

// The encoding a loaded file holds: its "meso:encoding" metadata if present (an unknown name
// is an input error), else float files → float32, two-channel files → rg8/rg16 by bit depth,
// others → rgb8/rgb16 (10-bit data cannot be told from 16-bit without the metadata).
Result<Encoding> detectEncoding(const LoadedImage& loaded, const std::string& path);

// The green convention stated by "meso:green": "gl" or "dx" (what convert and height2normal
// write), "+y (OpenGL)" or "-y (DirectX)" (what the baker writes); else kUnknown.
GreenConvention statedGreen(const LoadedImage& loaded);

// The kind of normal map a file meso wrote says it is, from its metadata: "meso:map" "normal"
// (or a "meso:tangent_space" key) is tangent-space, "object-normal" object-space; nullopt for
// files that state nothing (the caller guesses, guessNormalMap).
std::optional<NormalMapKind> statedNormalMapKind(const LoadedImage& loaded);

// An output error unless `path`'s format stores `encoding` without loss: 8-bit codes in .png,
// .tga, .tif, .exr; 16-bit codes (rgb16, rgb10a2, rg16, oct24, oct32) in .png or .tif only
// (.exr would store half floats, which hold 11 significant bits); float32 in .exr or .tif.
Status checkEncodingFile(const std::string& path, Encoding encoding);

// Writes encoded codes (encodeNormalMap's output) with the bit depth the encoding needs and
// metadata "meso:encoding", "meso:green" plus `extra`.
Status writeNormalMapFile(const std::string& path, const Image& codes, Encoding encoding,
                          GreenConvention green, std::map<std::string, std::string> extra = {});

std::optional<GreenConvention> parseGreen(std::string_view name);

struct NormalMapFile {
    Image normals;     // decoded unit vectors, three channels (empty after kCodesWhereEnough)
    Image codes;       // the file's values, as read (empty where codes8 holds them)
    CodeImage8 codes8; // kCodesWhereEnough, rgb8 from an 8-bit PNG: its codes, no floats
    Encoding encoding;
    GreenConvention green; // as stated by the file's metadata, else guessed (guess.green)
    NormalMapGuess guess;  // guessNormalMap of the codes (kind, green guess and confidence)
    bool greenStated = false;
};

enum class NormalMapDecode {
    kVectors,          // always decode the unit vectors
    kCodesWhereEnough, // leave `normals` empty where the codes are rgb8 / rgb16 (whose values
                       // are always in range and which the guess reads as they are), and
                       // keep an 8-bit PNG's rgb8 codes as `codes8`: a caller that can work on
                       // codes, such as block compression, skips float images of 12 and 16
                       // bytes a texel
};

// Reads and decodes a normal map. `encoding` overrides the file's (detectEncoding). Errors:
// unreadable file, values outside the encoding's range (decodeNormalMap).
Result<NormalMapFile> readNormalMapFile(const std::string& path,
                                        std::optional<Encoding> encoding = std::nullopt,
                                        NormalMapDecode decode = NormalMapDecode::kVectors);

} // namespace meso
