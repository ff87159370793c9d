#include <meso/io/block_normal_file.h>

#include <meso/io/image_io.h>

namespace meso {

Status writeBlockNormalMap(const std::string& path, const Image& normals,
                           std::optional<BlockFormat> format, GreenConvention green,
                           std::map<std::string, std::string> extra) {
    const bool objectSpace = extra.count("space") && extra.at("space") == "object";
    const BlockFormat chosen = format.value_or(objectSpace ? BlockFormat::kBc7 : BlockFormat::kBc5);
    if (chosen == BlockFormat::kBc4) {
        Error error = outputError(path, "bc4 holds one channel; a normal map needs bc5 (tangent "
                                        "space) or bc7");
        error.code = ExitCode::kUsage;
        return error;
    }
    Image codes(normals.width(), normals.height(), 3);
    for (size_t i = 0; i < codes.values().size(); ++i)
        codes.values()[i] = normals.values()[i] * 0.5f + 0.5f;
    ImageWriteOptions options;
    options.blockFormat = chosen;
    options.metadata = std::move(extra);
    if (chosen == BlockFormat::kBc7)
        options.metadata["encoding"] = "rgb8";
    else
        options.metadata["map"] = objectSpace ? "object-normal" : "normal";
    if (green != GreenConvention::kUnknown) options.metadata["green"] = toString(green);
    return writeImage(path, codes, options);
}

} // namespace meso
