#include <meso/jobs/mips_job.h>

#include <meso/jobs/option_names.h>
#include <meso/core/atomic_file.h>
#include <meso/core/text.h>
#include <meso/filter/color_mips.h>
#include <meso/filter/mip_pyramid.h>
#include <meso/filter/normal_mips.h>
#include <meso/io/texture/block_texture.h>
#include <meso/io/image/image_io.h>
#include <meso/io/texture/mip_chain_io.h>

#include <fmt/format.h>
#include <glm/glm.hpp>

#include <filesystem>

namespace meso {

namespace {

const JobField<MipsJob> kFields[] = {
    {"input", &MipsJob::input,
     "the texture: a tangent-space normal map (n = 2c - 1), or a colour or data map with "
     "--content",
     true, true},
    {"output", &MipsJob::output,
     "output: .exr/.tif hold every level, other formats one file per level (<stem>_mip<L>)", true,
     false, "-o"},
    {"method", choiceField(&MipsJob::method, mipMethodNames()),
     "box: average and renormalize; toksvig: keep the average's length; lean: slope moments "
     "(two textures); vmf: von Mises-Fisher lobes"},
    {"lobes", &MipsJob::lobes, "vmf lobes per texel (1 to 4), fitted by EM when > 1"},
    {"iterations", &MipsJob::iterations, "EM steps per texel (vmf with --lobes > 1; 1 to 200)"},
    {"roughness", &MipsJob::roughness,
     "also write a chain of perceptual roughness with the normals' variance folded in", true},
    {"base-roughness", &MipsJob::baseRoughness,
     "the material's perceptual roughness at level 0 (for --roughness; 0 to 1)"},
    {"bits", &MipsJob::bits, "8, 16 or 32 bits per channel (default 0: by format)"},
    {"format", choiceField(&MipsJob::format, withNone("auto", blockFormatChoices())),
     "block format of a .dds / .ktx2 chain (auto: bc5 for box, bc7 for toksvig and vmf; bc5 "
     "keeps the direction only); a .dds / .ktx2 roughness chain is bc4"},
    {"bc7-quality", choiceField(&MipsJob::bc7Quality, bc7QualityNames()),
     "bc7 encoder effort: fast, default (about 4 dB over mode 6 alone on colour), slow"},
    {"content", choiceField(&MipsJob::content, mipContentNames()),
     "normal: a tangent-space normal map (--method); color: sRGB colour, filtered in linear "
     "light; data: values filtered as stored (roughness, AO, masks)"},
    {"filter", choiceField(&MipsJob::filter, mipFilterNames()),
     "the filter of color and data chains: box (area), kaiser (windowed sinc) or lanczos (3 "
     "lobes)"},
    {"wrap", choiceField(&MipsJob::wrap, edgeModeNames()),
     "edges of color and data chains: clamp, or repeat for tiling textures"},
    {"alpha-cutoff", &MipsJob::alphaCutoff,
     "color and data: keep the share of texels with alpha >= this cut-off (0 to 1) on every "
     "level, as alpha-tested cut-outs are drawn (default -1: off)"},
    {"zstd", &MipsJob::zstd, "zstd supercompression level of .ktx2 chains (1-22; 0: none)"},
};

// The block format of a .dds / .ktx2 normal chain: format, else bc5 for box (unit normals)
// and bc7 for toksvig and vmf (their lengths and weights need all four channels).
BlockFormat chainBlockFormat(const MipsJob& job, MipMethod method) {
    if (job.format) return *job.format;
    return method == MipMethod::kBox ? BlockFormat::kBc5 : BlockFormat::kBc7;
}

// bc5 keeps a texel's direction only: toksvig's average and vmf's lobe axis, renormalized,
// as codes (the spread they held goes to the roughness chain).
std::vector<Image> unitDirectionCodes(const std::vector<Image>& levels) {
    std::vector<Image> out;
    for (const Image& level : levels) {
        Image codes(level.width(), level.height(), 3);
        for (size_t i = 0; i < level.pixelCount(); ++i) {
            const float* c = level.data() + i * size_t(level.channels());
            glm::vec3 n(c[0] * 2 - 1, c[1] * 2 - 1, c[2] * 2 - 1);
            n = glm::length(n) > 1e-6f ? glm::normalize(n) : glm::vec3(0, 0, 1);
            for (int k = 0; k < 3; ++k) codes.data()[3 * i + size_t(k)] = n[k] * 0.5f + 0.5f;
        }
        out.push_back(std::move(codes));
    }
    return out;
}

int defaultBits(const std::string& ext, bool signedValues) {
    if (ext == ".exr" || ext == ".hdr") return 32;
    if (ext == ".tif" || ext == ".tiff") return signedValues ? 32 : 16;
    if (ext == ".tga") return 8;
    return 16;
}

bool isFloatFile(const std::string& ext, int bits) {
    return ext == ".exr" || ext == ".hdr" || ((ext == ".tif" || ext == ".tiff") && bits == 32);
}

// Whether `path` can hold a texture of `channels` channels (signed or not) at `bits`.
Status checkFormatHolds(const std::string& path, const std::string& what, int channels,
                        bool signedValues, int bits) {
    const std::string ext = lowerExtension(path);
    Error error = usageError(path, {});
    if (!isWritableImageExtension(path)) {
        error.problem = "unknown image extension (use .exr, .tif, .png, .tga or .hdr)";
        return error;
    }
    if (signedValues && (!isFloatFile(ext, bits) || ext == ".hdr")) {
        error.problem = what + " holds signed, unbounded values that " + ext +
                        (isFloatFile(ext, bits) ? "" : fmt::format(" at {} bits", bits)) +
                        " cannot store; write .exr, or .tif with --bits 32";
        return error;
    }
    if (ext == ".hdr" && channels != 3) {
        error.problem = fmt::format("{} needs {} channel{}; Radiance HDR holds exactly 3 "
                                    "(write .exr, .tif or .png)",
                                    what, channels, channels == 1 ? "" : "s");
        return error;
    }
    return {};
}

// The chain of a colour or data map (filter/color_mips.h): colour decoded from sRGB, filtered
// in linear light and encoded again on writing; data as stored.
Result<JobResult> runValueMipsJob(const MipsJob& o) {
    if (o.input.empty() || o.output.empty()) return usageError("mips needs an input and --output");
    if (o.method != MipMethod::kBox || o.lobes != 1 || !o.roughness.empty() || o.baseRoughness != 0)
        return usageError("--method, --lobes, --roughness and --base-roughness apply to "
                          "--content normal; a " +
                          optionName(o.content) + " chain's filter is --filter");
    if (o.alphaCutoff >= 0 && (o.alphaCutoff <= 0 || o.alphaCutoff >= 1))
        return usageError("--alpha-cutoff takes a value between 0 and 1 (both excluded)");
    if (o.bits != 0 && o.bits != 8 && o.bits != 16 && o.bits != 32)
        return usageError("--bits takes 8, 16 or 32");
    const bool color = o.content == MipContent::kColor;
    Result<LoadedImage> loaded =
        readImage(o.input, color ? ColorSpace::kSrgb : ColorSpace::kLinear);
    if (!loaded) return loaded.error();
    const Image& image = loaded->image;
    const std::optional<float> cutoff =
        o.alphaCutoff >= 0 ? std::optional<float>(o.alphaCutoff) : std::nullopt;
    if (cutoff && alphaChannel(image) < 0)
        return usageError(o.input,
                          fmt::format("--alpha-cutoff needs alpha, and this image has {} "
                                      "channel{} (alpha is the 2nd of two or the 4th of four)",
                                      image.channels(), image.channels() == 1 ? "" : "s"));

    // Plan every file and refuse bad combinations before any work.
    const std::string ext = lowerExtension(o.output);
    const int sourceBits = loaded->info.isFloat ? 32 : loaded->info.bitsPerChannel;
    const int bits = o.bits                           ? o.bits
                     : ext == ".exr" || ext == ".hdr" ? 32
                                                      : std::min(sourceBits, 16);
    if (Status s = checkFormatHolds(o.output, "the " + optionName(o.content) + " chain",
                                    image.channels(), false, bits);
        !s)
        return s.error();
    const bool blockOutput = isBlockTextureExtension(o.output);
    if (o.format && !blockOutput)
        return usageError(o.output,
                          "--format " + optionName(*o.format) + " needs a .dds or .ktx2 output");
    std::optional<BlockFormat> blockFormat;
    if (o.format)
        blockFormat = o.format;
    else if (blockOutput && image.channels() == 1)
        blockFormat = BlockFormat::kBc4;
    else if (blockOutput)
        blockFormat = BlockFormat::kBc7;
    if (blockFormat == BlockFormat::kBc5)
        return usageError(o.output, "bc5 holds tangent-space normal maps; a " +
                                        optionName(o.content) +
                                        " chain needs bc4 (one channel) or bc7");
    const int levelCount = mipLevelCount(image.width(), image.height());
    const std::vector<std::string> outputs = mipChainFiles(o.output, levelCount);
    const std::vector<std::string> inputs{o.input};
    if (Status s = checkOutputs(outputs, inputs); !s) return s.error();

    ValueMipOptions options;
    options.filter = o.filter;
    options.edges = o.wrap;
    options.alphaCutoff = cutoff;
    MipChainOutput out;
    out.path = o.output;
    out.levels = buildValueMips(image, options);
    out.options.bits = bits;
    out.options.space = color ? ColorSpace::kSrgb : ColorSpace::kLinear;
    out.options.blockFormat = blockFormat;
    out.options.bc7Quality = o.bc7Quality;
    out.options.zstdLevel = o.zstd;
    out.options.metadata = {{"mip_method", optionName(o.filter)},
                            {"content", optionName(o.content)},
                            {"source", std::filesystem::path(o.input).filename().string()}};
    if (cutoff) out.options.metadata["alpha_cutoff"] = fmt::format("{}", *cutoff);
    if (Status s = writeMipChains({&out, 1}); !s) return s.error();

    const LevelSize last = mipLevelSize(image.width(), image.height(), levelCount - 1);
    std::string report =
        fmt::format("{}: {} levels ({}x{} .. {}x{}), {} filtered with {}{}, {} file{}:", o.input,
                    levelCount, image.width(), image.height(), last.width, last.height,
                    color ? "colour in linear light" : "data", optionName(o.filter),
                    cutoff ? fmt::format(", alpha coverage {:.1f}% kept at cut-off {}",
                                         100 * alphaCoverage(image, *cutoff), *cutoff)
                           : std::string(),
                    outputs.size(), outputs.size() == 1 ? "" : "s");
    for (const std::string& f : outputs) report += "\n  " + f;
    return JobResult{outputs, report};
}

} // namespace

JobFields<MipsJob> mipsJobFields() { return kFields; }

Result<JobResult> runMipsJob(const MipsJob& o, const JobHooks& hooks) {
    if (o.zstd < 0 || o.zstd > 22)
        return usageError("--zstd takes a level from 1 to 22 (0: none), not " +
                          std::to_string(o.zstd));
    if (o.zstd > 0 && lowerExtension(o.output) != ".ktx2")
        return usageError(o.output, "--zstd needs a .ktx2 output");
    if (o.content != MipContent::kNormal) return runValueMipsJob(o);
    if (o.filter != MipFilter::kBox || o.wrap != EdgeMode::kClamp || o.alphaCutoff >= 0)
        return usageError("--filter, --wrap and --alpha-cutoff apply to --content color and "
                          "data; a normal map's filter is --method");
    if (o.input.empty() || o.output.empty()) return usageError("mips needs an input and --output");
    if (o.lobes < 1 || o.lobes > 4) return usageError("--lobes takes 1 to 4");
    if (o.iterations < 1 || o.iterations > 200) return usageError("--iterations takes 1 to 200");
    if (o.baseRoughness < 0 || o.baseRoughness > 1)
        return usageError("--base-roughness takes 0 to 1");
    if (o.bits != 0 && o.bits != 8 && o.bits != 16 && o.bits != 32)
        return usageError("--bits takes 8, 16 or 32");
    const MipMethod method = o.method;
    if (o.lobes > 1 && method != MipMethod::kVmf)
        return usageError("--lobes applies to --method vmf only");

    Result<LoadedImage> loaded = readImage(o.input);
    if (!loaded) return loaded.error();
    Result<DecodedNormals> normals = decodeNormalMap(loaded->image, o.input);
    if (!normals) return normals.error();
    const int levelCount = mipLevelCount(normals->width, normals->height);

    // Plan every file and refuse bad combinations before any work.
    NormalMipOptions options;
    options.method = method;
    options.lobes = o.lobes;
    options.emIterations = o.iterations;
    options.baseRoughness = o.baseRoughness;
    const bool signedValues = method == MipMethod::kLean;
    const int channels = method == MipMethod::kBox || method == MipMethod::kToksvig ? 3 : 4;
    const int bits = o.bits ? o.bits : defaultBits(lowerExtension(o.output), signedValues);
    const std::string what = method == MipMethod::kLean  ? "lean (slope moments)"
                             : method == MipMethod::kVmf ? "vmf (lobe RGB + weight)"
                                                         : optionName(o.method);
    if (Status s = checkFormatHolds(o.output, what, channels, signedValues, bits); !s)
        return s.error();
    const bool blockOutput = isBlockTextureExtension(o.output);
    if (o.format && !blockOutput)
        return usageError(o.output,
                          "--format " + optionName(*o.format) + " needs a .dds or .ktx2 output");
    const BlockFormat blockFormat = chainBlockFormat(o, method);
    if (blockOutput && blockFormat == BlockFormat::kBc4)
        return usageError(o.output, "bc4 holds one channel; a normal chain needs bc5 or bc7");
    const int roughnessBits = o.bits ? o.bits : defaultBits(lowerExtension(o.roughness), false);
    if (!o.roughness.empty())
        if (Status s =
                checkFormatHolds(o.roughness, "the roughness chain", 1, false, roughnessBits);
            !s)
            return s.error();
    std::vector<std::string> outputs;
    const std::vector<std::string> suffixes =
        method == MipMethod::kLean ? std::vector<std::string>{"", "_moments_xy"}
        : method == MipMethod::kVmf
            ? [&] {
                  std::vector<std::string> s{""};
                  for (int j = 1; j < o.lobes; ++j) s.push_back("_lobe" + std::to_string(j));
                  return s;
              }()
            : std::vector<std::string>{""};
    for (const std::string& suffix : suffixes)
        for (const std::string& f : mipChainFiles(withStemSuffix(o.output, suffix), levelCount))
            outputs.push_back(suffix.empty() && holdsMipLevels(o.output) ? o.output : f);
    if (!o.roughness.empty())
        for (const std::string& f : mipChainFiles(o.roughness, levelCount)) outputs.push_back(f);
    const std::vector<std::string> inputs{o.input};
    if (Status s = checkOutputs(outputs, inputs); !s) return s.error();
    for (size_t i = 0; i < outputs.size(); ++i)
        for (size_t j = i + 1; j < outputs.size(); ++j)
            if (std::filesystem::path(outputs[i]).lexically_normal() ==
                std::filesystem::path(outputs[j]).lexically_normal())
                return outputError(outputs[i], "two outputs name the same file");

    if (normals->offSphere > 0)
        hooks.warn(fmt::format(
            "'{}': {:.1f}% of texels ({} of {}) are off the unit sphere "
            "(|2c - 1| outside 1 +- {}){}; renormalized them",
            o.input, 100.0 * normals->offSphereShare(), normals->offSphere, normals->normals.size(),
            kUnitTolerance,
            normals->zeroLength ? fmt::format(", {} of zero length set to +Z", normals->zeroLength)
                                : std::string()));

    const NormalMipChain chain = buildNormalMips(*normals, options);
    std::vector<MipChainOutput> chains;
    for (const MipTexture& texture : chain.textures) {
        MipChainOutput out;
        out.path = withStemSuffix(o.output, texture.suffix);
        out.levels = texture.levels;
        out.options.bits = bits;
        out.options.metadata = {{"mip_method", optionName(o.method)},
                                {"layout", texture.layout},
                                {"source", std::filesystem::path(o.input).filename().string()}};
        if (method == MipMethod::kVmf) out.options.metadata["lobes"] = std::to_string(o.lobes);
        if (blockOutput) {
            out.options.blockFormat = blockFormat;
            out.options.bc7Quality = o.bc7Quality;
            out.options.zstdLevel = o.zstd;
            // ASTC holds box chains as x, y (the normal layout), the others' four channels.
            if (isAstc(blockFormat) && method == MipMethod::kBox)
                out.options.metadata["map"] = "normal";
            if (blockFormat == BlockFormat::kBc5) {
                if (method != MipMethod::kBox) {
                    out.levels = unitDirectionCodes(texture.levels);
                    out.options.metadata["layout"] =
                        "RG = x, y of the unit direction of: " + texture.layout +
                        " (the spread is in the roughness chain)";
                }
                out.options.metadata["map"] = "normal";
            }
        }
        chains.push_back(std::move(out));
    }
    if (!o.roughness.empty()) {
        MipChainOutput out;
        out.path = o.roughness;
        out.levels = chain.roughness;
        out.options.bits = roughnessBits;
        out.options.zstdLevel = lowerExtension(o.roughness) == ".ktx2" ? o.zstd : 0;
        out.options.metadata = {
            {"mip_method", optionName(o.method)},
            {"layout", "R = perceptual roughness (glTF), alpha = R^2, alpha^2 = alpha0^2 + 2 "
                       "sigma^2 of the texel's normals"},
            {"base_roughness", fmt::format("{}", o.baseRoughness)}};
        chains.push_back(std::move(out));
    }
    if (Status s = writeMipChains(chains); !s) return s.error();
    const LevelSize last = mipLevelSize(normals->width, normals->height, levelCount - 1);
    std::string report = fmt::format(
        "{}: {} levels ({}x{} .. {}x{}), method {}{}, {} file{}:", o.input, levelCount,
        normals->width, normals->height, last.width, last.height, optionName(o.method),
        method == MipMethod::kVmf ? fmt::format(" ({} lobe{})", o.lobes, o.lobes > 1 ? "s" : "")
                                  : "",
        outputs.size(), outputs.size() == 1 ? "" : "s");
    for (const std::string& f : outputs) report += "\n  " + f;
    return JobResult{outputs, report};
}

} // namespace meso
