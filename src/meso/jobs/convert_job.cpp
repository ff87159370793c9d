#include <meso/jobs/convert_job.h>

#include <meso/jobs/option_names.h>
#include <meso/core/atomic_file.h>
#include <meso/core/progress.h>
#include <meso/core/text.h>
#include <meso/io/texture/block_normal_file.h>
#include <meso/io/texture/block_texture.h>
#include <meso/io/image/image_io.h>
#include <meso/io/mesh/mesh_io.h>
#include <meso/io/image/normal_map_file.h>
#include <meso/maps/green_flip.h>
#include <meso/maps/space_conversion.h>
#include <meso/tangent/tangent_space.h>

#include <fmt/format.h>

namespace meso {

namespace {

const JobField<ConvertJob> kFields[] = {
    {"input", &ConvertJob::input, "normal map", true, true},
    {"output", &ConvertJob::output, "output normal map", true, false, "-o"},
    {"encoding", choiceField(&ConvertJob::encoding, withNone("same", encodingChoices())),
     "output encoding (same: the input's)"},
    {"input-encoding", choiceField(&ConvertJob::inputEncoding, withNone("auto", encodingChoices())),
     "input encoding (auto: meso:encoding metadata, else by channels and depth)"},
    {"y", choiceField(&ConvertJob::y, withNone("same", greenNames())),
     "output green convention; differs from the input's: green is flipped"},
    {"input-y", choiceField(&ConvertJob::inputY, withNone("auto", greenNames())),
     "input green convention (auto: meso:green metadata, else guessed)"},
    {"dither", choiceField(&ConvertJob::dither, ditherNames()), "dithering of 8-bit encodings"},
    {"space", choiceField(&ConvertJob::space, withNone("", mapSpaceNames())),
     "output space (needs --mesh): tangent (from an object-space map) or object"},
    {"mesh", &ConvertJob::mesh, "mesh whose MikkTSpace frames define tangent space", true},
    {"format", choiceField(&ConvertJob::format, withNone("auto", blockFormatChoices())),
     "block format of a .dds / .ktx2 output (auto: bc5 for tangent space, bc7 for object space; "
     "bc1, bc3, bc6h and bc6h_sf store any texture's texels as they are: colour, alpha, HDR; "
     "bc7 and astc* do so for a map that is not a normal map: --content)"},
    {"bc7-quality", choiceField(&ConvertJob::bc7Quality, bc7QualityNames()),
     "bc7 encoder effort: fast, default (about 4 dB over mode 6 alone on colour), slow"},
    {"astc-normal", choiceField(&ConvertJob::astcNormal, astcNormalNames()),
     "ASTC layout of a tangent-space map: xxxy (x in RGB, y in A, as Unreal and Unity ship) or "
     "rg (x in R, y in G)"},
    {"zstd", &ConvertJob::zstd, "zstd supercompression level of a .ktx2 output (1-22; 0: none)"},
    {"content", choiceField(&ConvertJob::content, convertContentNames()),
     "what the map is, for bc7 and astc* outputs: auto (a normal map where it looks like one), "
     "normal, or texture (its texels stored as they are; also for bc4)"},
    {"force", &ConvertJob::force, "convert maps that do not look like the expected space"},
};

// The block-file options the output flags give: zstd level, ASTC layout.
Result<BlockFileOptions> blockFileOptions(const ConvertJob& job) {
    if (job.zstd < 0 || job.zstd > 22)
        return usageError("--zstd takes a level from 1 to 22 (0: none), not " +
                          std::to_string(job.zstd));
    if (job.zstd > 0 && lowerExtension(job.output) != ".ktx2")
        return usageError(job.output, "--zstd needs a .ktx2 output");
    BlockFileOptions options;
    options.zstdLevel = job.zstd;
    options.astcRg = job.astcNormal == AstcNormalLayout::kRg;
    options.bc7Quality = job.bc7Quality;
    return options;
}

// --format's name ("auto" when unset), for messages.
const std::string& formatName(const ConvertJob& job) {
    static const std::string automatic = "auto";
    return job.format ? optionName(*job.format) : automatic;
}

// Formats for textures of any kind: their texels are stored as read, with none of the
// normal-map handling (green, encoding, space).
bool isTextureFormat(std::optional<BlockFormat> format) {
    return format == BlockFormat::kBc1 || format == BlockFormat::kBc3 ||
           format == BlockFormat::kBc6h || format == BlockFormat::kBc6hSigned;
}

// A colour (bc1, bc3; bc7 and ASTC of a map that is no normal map) or HDR (bc6h, bc6h_sf)
// texture to blocks. 8-bit PNGs are encoded from their codes as stored; other files from their
// values (floats as they are for bc6h). The KTX2 options (--zstd) apply.
Result<JobResult> convertTexture(const ConvertJob& job) {
    if (job.space || job.y || job.encoding)
        return usageError(job.output,
                          "--format " + formatName(job) +
                              " stores a texture's texels as they are; --space, --y and "
                              "--encoding apply to normal maps");
    const BlockFormat format = *job.format;
    Result<BlockFileOptions> block = blockFileOptions(job);
    if (!block) return block.error();
    Progress progress("convert", 2, "steps");
    Result<LoadedImage> loaded =
        isHdrFormat(format) ? readImage(job.input) : readImageCodes8(job.input);
    if (!loaded) return loaded.error();
    progress.advance(1);
    const std::map<std::string, std::string> metadata = {{"map", "texture"}};
    if (!loaded->codes8.empty()) {
        Result<BlockTexture> texture = encodeBlockTexture(loaded->codes8, format, false, metadata,
                                                          job.output, block->bc7Quality);
        if (!texture) return texture.error();
        texture->zstdLevel = block->zstdLevel;
        AtomicFile file(job.output);
        MESO_TRY(writeBlockTexture(file.temporaryPath().string(), job.output, *texture));
        MESO_TRY(file.commit());
    } else {
        ImageWriteOptions options;
        options.blockFormat = format;
        options.metadata = metadata;
        options.bc7Quality = block->bc7Quality;
        options.zstdLevel = block->zstdLevel;
        MESO_TRY(writeImage(job.output, loaded->image, options));
    }
    progress.advance(1);
    return JobResult{{job.output}, {}};
}

// space: object-space map → tangent-space map for the mesh's MikkTSpace frames, or back.
Result<JobResult> convertSpace(const ConvertJob& job, NormalMapFile& file, Encoding encoding,
                               const JobHooks& hooks) {
    const bool toTangent = job.space == MapSpace::kTangent;
    const NormalMapKind expected =
        toTangent ? NormalMapKind::kObjectSpace : NormalMapKind::kTangentSpace;
    if (file.guess.kind != expected && !job.force)
        return inputError(job.input, std::string("looks like ") + toString(file.guess.kind) +
                                         "; --space " + optionName(*job.space) + " converts " +
                                         (toTangent ? "an object-space" : "a tangent-space") +
                                         " map (--force to convert anyway)");
    Result<Mesh> mesh = readMesh(job.mesh);
    if (!mesh) return mesh.error();
    if (!mesh->hasUvs()) return inputError(job.mesh, "mesh has no UVs");
    Result<Mesh> framed = withTangents(*mesh, TangentMethod::kMikkTSpace, 0, job.mesh);
    if (!framed) return framed.error();
    Progress progress("convert", 3, "steps");
    const Image& in = file.normals;
    const TexelCoverage coverage = rasterizeUvTexels(*framed, 0, in.width(), in.height());
    if (coverage.coveredCount() == 0)
        return inputError(job.mesh, "its UVs cover no texel of the map");
    progress.advance(1);
    GreenConvention green = GreenConvention::kUnknown;
    Image out;
    if (toTangent) {
        green = job.y == GreenConvention::kDirectX ? GreenConvention::kDirectX
                                                   : GreenConvention::kOpenGl;
        out = objectToTangentSpace(in, *framed, coverage);
        if (green == GreenConvention::kDirectX) flipGreen(out);
    } else {
        GreenConvention from = job.inputY.value_or(file.green);
        if (from == GreenConvention::kUnknown) {
            hooks.warn("'" + job.input +
                       "': green convention unknown, assuming gl (set --input-y)");
            from = GreenConvention::kOpenGl;
        }
        Image tangent = in;
        if (from == GreenConvention::kDirectX) flipGreen(tangent);
        out = tangentToObjectSpace(tangent, *framed, coverage);
    }
    progress.advance(1);
    const double share = double(coverage.coveredCount()) / double(coverage.triangle.size());
    const std::map<std::string, std::string> metadata = {
        {"space", toTangent ? "tangent" : "object"}, {"uv_coverage", fmt::format("{:.4f}", share)}};
    Result<BlockFileOptions> blockOptions = blockFileOptions(job);
    if (!blockOptions) return blockOptions.error();
    if (Status s =
            isBlockTextureExtension(job.output)
                ? writeBlockNormalMap(job.output, out, job.format, green, metadata, *blockOptions)
                : writeNormalMapFile(job.output, encodeNormalMap(out, encoding, job.dither),
                                     encoding, green, metadata);
        !s)
        return s.error();
    progress.advance(1);
    if (share < 1.0)
        hooks.warn(fmt::format(
            "the mesh's UVs cover {:.1f}% of the map; the rest is written flat (+Z)", 100 * share));
    return JobResult{{job.output}, {}};
}

} // namespace

JobFields<ConvertJob> convertJobFields() { return kFields; }

Result<JobResult> runConvertJob(const ConvertJob& job, const JobHooks& hooks) {
    if (job.input.empty() || job.output.empty())
        return usageError("convert needs an input and --output");
    std::vector<std::string> inputs = {job.input};
    if (!job.mesh.empty()) inputs.push_back(job.mesh);
    const std::string outputs[] = {job.output};
    if (Status s = checkOutputs(outputs, inputs); !s) return s.error();
    if (!job.space != job.mesh.empty()) return usageError("--space and --mesh go together");
    const bool blockOutput = isBlockTextureExtension(job.output);
    // bc7 and ASTC hold textures as well as normal maps: --content texture (also for bc4, which
    // holds no normal map), or under auto a map that does not look like a normal map and no
    // normal-map option, goes the texture path, its texels stored as they are (ASTC's normal
    // layouts would keep x and y only).
    const bool either = job.format == BlockFormat::kBc4 || job.format == BlockFormat::kBc7 ||
                        (job.format && isAstc(*job.format));
    const bool texture = job.content == ConvertContent::kTexture;
    if (texture && !(either || isTextureFormat(job.format)))
        return usageError("--content texture needs a bc4, bc7 or astc* .dds / .ktx2 output",
                          job.output);
    if (isTextureFormat(job.format) || texture) {
        if (!blockOutput)
            return usageError(job.output,
                              "--format " + formatName(job) + " needs a .dds or .ktx2 output");
        return convertTexture(job);
    }
    // Block files from rgb codes need no unit vectors: the encoder reads the codes as stored.
    Result<NormalMapFile> file = readNormalMapFile(
        job.input, job.inputEncoding,
        blockOutput && !job.space ? NormalMapDecode::kCodesWhereEnough : NormalMapDecode::kVectors);
    if (!file) return file.error();
    const bool normalOptions = job.space || job.y || job.encoding;
    if (blockOutput && either && job.format != BlockFormat::kBc4 &&
        job.content == ConvertContent::kAuto && !normalOptions && !job.force &&
        file->guess.kind == NormalMapKind::kNotNormalMap)
        return convertTexture(job);
    const Encoding encoding = job.encoding.value_or(decodingEncoding(file->encoding));
    if (job.format && !blockOutput)
        return usageError(job.output,
                          "--format " + formatName(job) + " needs a .dds or .ktx2 output");
    if (!blockOutput)
        if (Status s = checkEncodingFile(job.output, encoding); !s) return s.error();
    const bool tangentOut = !job.space ? file->guess.kind == NormalMapKind::kTangentSpace
                                       : job.space == MapSpace::kTangent;
    if (blockOutput && (job.format == BlockFormat::kBc5 || (!job.format && !job.space)) &&
        !tangentOut && !job.force)
        return usageError(job.input,
                          std::string("bc5 holds tangent-space normal maps, and this map is not "
                                      "one (it looks like: ") +
                              toString(file->guess.kind) +
                              "); use --format bc7, or --force to store its x and y anyway");

    Result<BlockFileOptions> blockOptions = blockFileOptions(job);
    if (!blockOptions) return blockOptions.error();
    if (job.space) return convertSpace(job, *file, encoding, hooks);
    GreenConvention from = GreenConvention::kUnknown;
    if (job.inputY) {
        from = *job.inputY;
    } else if (file->green != GreenConvention::kUnknown) {
        from = file->green;
        if (!file->greenStated && job.y)
            hooks.warn(fmt::format("'{}': green convention guessed as {} (confidence {:.2f}); set "
                                   "--input-y to override",
                                   job.input, toString(from), file->guess.greenConfidence));
    } else if (job.y) {
        return inputError(job.input, "green convention unknown (no meso:green metadata, no "
                                     "confident guess): set --input-y");
    }
    const GreenConvention to = job.y.value_or(from);

    Progress progress("convert", 2, "steps");
    const bool flip = from != GreenConvention::kUnknown && to != from;
    if (blockOutput) {
        // Codes as read where there are no vectors: 8-bit ones straight from the PNG.
        const bool from8 = !file->codes8.empty(), fromCodes = file->normals.empty();
        if (flip) {
            if (from8)
                flipGreenCodes(file->codes8);
            else if (fromCodes)
                flipGreenCodes(file->codes, file->encoding);
            else
                flipGreen(file->normals);
        }
        progress.advance(1);
        const std::optional<BlockFormat> format = job.format;
        const BlockFileOptions& b = *blockOptions;
        if (Status s = from8 ? writeBlockNormalCodes(job.output, file->codes8, format, to, {}, b)
                       : fromCodes
                           ? writeBlockNormalCodes(job.output, file->codes, format, to, {}, b)
                           : writeBlockNormalMap(job.output, file->normals, format, to, {}, b);
            !s)
            return s.error();
        progress.advance(1);
        return JobResult{{job.output}, {}};
    }
    Image codes;
    if (encoding == decodingEncoding(file->encoding) && !file->codes.empty()) {
        // Same encoding: work on the codes, so that an unchanged map keeps its bits exactly.
        codes = std::move(file->codes);
        if (flip) flipGreenCodes(codes, encoding);
    } else {
        if (flip) flipGreen(file->normals);
        codes = encodeNormalMap(file->normals, encoding, job.dither);
    }
    progress.advance(1);
    if (Status s = writeNormalMapFile(job.output, codes, encoding, to); !s) return s.error();
    progress.advance(1);
    return JobResult{{job.output}, {}};
}

} // namespace meso
