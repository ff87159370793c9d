// meso mips IN -o OUT [--method box|toksvig|lean|vmf] [--lobes K] [--roughness OUT_R]: a full
// mip chain of a tangent-space normal map that keeps the distribution of normals each texel
// covers (src/meso/filter/normal_mips.h). OpenEXR and TIFF hold all levels in one file, other
// formats get one file per level; methods with several textures write `<stem>_<suffix><ext>`.
#include "command.h"

#include <meso/core/text.h>

#include <meso/core/atomic_file.h>
#include <meso/filter/mip_pyramid.h>
#include <meso/filter/normal_mips.h>
#include <meso/io/block_texture.h>
#include <meso/io/image_io.h>
#include <meso/io/mip_chain_io.h>

#include <fmt/format.h>
#include <glm/glm.hpp>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

namespace meso::cli {

namespace {

struct MipsOptions {
    std::string input;
    std::string output;
    std::string method = "box";
    int lobes = 1;
    int iterations = 12;
    std::string roughness;
    double baseRoughness = 0;
    int bits = 0; // 0: by format
    std::string format = "auto";
};

// The block format of a .dds / .ktx2 normal chain: --format, else bc5 for box (unit normals)
// and bc7 for toksvig and vmf (their lengths and weights need all four channels).
BlockFormat chainBlockFormat(const MipsOptions& o, MipMethod method) {
    if (o.format != "auto") return *parseBlockFormat(o.format);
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
    Error error{path, {}, {}, ExitCode::kUsage};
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

int runMips(const MipsOptions& o) {
    const MipMethod method = *parseMipMethod(o.method);
    if (o.lobes > 1 && method != MipMethod::kVmf)
        return reportError({"", {}, "--lobes applies to --method vmf only", ExitCode::kUsage});

    Result<LoadedImage> loaded = readImage(o.input);
    if (!loaded) return reportError(loaded.error());
    Result<DecodedNormals> normals = decodeNormalMap(loaded->image, o.input);
    if (!normals) return reportError(normals.error());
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
                                                         : o.method;
    if (Status s = checkFormatHolds(o.output, what, channels, signedValues, bits); !s)
        return reportError(s.error());
    const bool blockOutput = isBlockTextureExtension(o.output);
    if (o.format != "auto" && !blockOutput)
        return reportError({o.output,
                            {},
                            "--format " + o.format + " needs a .dds or .ktx2 output",
                            ExitCode::kUsage});
    const BlockFormat blockFormat = chainBlockFormat(o, method);
    if (blockOutput && blockFormat == BlockFormat::kBc4)
        return reportError({o.output,
                            {},
                            "bc4 holds one channel; a normal chain needs bc5 or bc7",
                            ExitCode::kUsage});
    const int roughnessBits = o.bits ? o.bits : defaultBits(lowerExtension(o.roughness), false);
    if (!o.roughness.empty())
        if (Status s =
                checkFormatHolds(o.roughness, "the roughness chain", 1, false, roughnessBits);
            !s)
            return reportError(s.error());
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
    if (Status s = checkOutputs(outputs, inputs); !s) return reportError(s.error());
    for (size_t i = 0; i < outputs.size(); ++i)
        for (size_t j = i + 1; j < outputs.size(); ++j)
            if (std::filesystem::path(outputs[i]).lexically_normal() ==
                std::filesystem::path(outputs[j]).lexically_normal())
                return reportError(outputError(outputs[i], "two outputs name the same file"));

    if (normals->offSphere > 0)
        warn(fmt::format("'{}': {:.1f}% of texels ({} of {}) are off the unit sphere "
                         "(|2c - 1| outside 1 +- {}){}; renormalized them",
                         o.input, 100.0 * normals->offSphereShare(), normals->offSphere,
                         normals->normals.size(), kUnitTolerance,
                         normals->zeroLength
                             ? fmt::format(", {} of zero length set to +Z", normals->zeroLength)
                             : std::string()));

    const NormalMipChain chain = buildNormalMips(*normals, options);
    std::vector<MipChainOutput> chains;
    for (const MipTexture& texture : chain.textures) {
        MipChainOutput out;
        out.path = withStemSuffix(o.output, texture.suffix);
        out.levels = texture.levels;
        out.options.bits = bits;
        out.options.metadata = {{"mip_method", o.method},
                                {"layout", texture.layout},
                                {"source", std::filesystem::path(o.input).filename().string()}};
        if (method == MipMethod::kVmf) out.options.metadata["lobes"] = std::to_string(o.lobes);
        if (blockOutput) {
            out.options.blockFormat = blockFormat;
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
        out.options.metadata = {
            {"mip_method", o.method},
            {"layout", "R = perceptual roughness (glTF), alpha = R^2, alpha^2 = alpha0^2 + 2 "
                       "sigma^2 of the texel's normals"},
            {"base_roughness", fmt::format("{}", o.baseRoughness)}};
        chains.push_back(std::move(out));
    }
    if (Status s = writeMipChains(chains); !s) return reportError(s.error());
    const LevelSize last = mipLevelSize(normals->width, normals->height, levelCount - 1);
    std::printf("%s: %d levels (%dx%d .. %dx%d), method %s%s, %zu file%s:\n", o.input.c_str(),
                levelCount, normals->width, normals->height, last.width, last.height,
                o.method.c_str(),
                method == MipMethod::kVmf
                    ? fmt::format(" ({} lobe{})", o.lobes, o.lobes > 1 ? "s" : "").c_str()
                    : "",
                outputs.size(), outputs.size() == 1 ? "" : "s");
    for (const std::string& f : outputs) std::printf("  %s\n", f.c_str());
    return 0;
}

} // namespace

RunCommand addMipsCommand(CLI::App& parent, const GlobalOptions&) {
    auto o = std::make_shared<MipsOptions>();
    CLI::App* sub = parent.add_subcommand(
        "mips", "mip chain of a normal map that keeps each texel's distribution of normals");
    sub->add_option("input", o->input, "tangent-space normal map (n = 2c - 1)")->required();
    sub->add_option("-o,--output", o->output,
                    "output: .exr/.tif/.dds/.ktx2 hold every level, other formats one file per "
                    "level (<stem>_mip<L>)")
        ->required();
    addChoice(*sub, "--method", o->method, {"box", "toksvig", "lean", "vmf"},
              "box: average and renormalize; toksvig: keep the average's length; lean: slope "
              "moments (two textures); vmf: von Mises-Fisher lobes");
    sub->add_option("--lobes", o->lobes, "vmf lobes per texel, fitted by EM when > 1")
        ->check(CLI::Range(1, 4))
        ->capture_default_str();
    sub->add_option("--iterations", o->iterations, "EM steps per texel (vmf with --lobes > 1)")
        ->check(CLI::Range(1, 200))
        ->capture_default_str();
    sub->add_option(
        "--roughness", o->roughness,
        "also write a chain of perceptual roughness with the normals' variance folded in");
    sub->add_option("--base-roughness", o->baseRoughness,
                    "the material's perceptual roughness at level 0 (for --roughness)")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    sub->add_option("--bits", o->bits, "8, 16 or 32 bits per channel (default: by format)")
        ->check(CLI::IsMember({8, 16, 32}));
    std::vector<std::string> formats = blockFormatNames();
    formats.insert(formats.begin(), "auto");
    addChoice(*sub, "--format", o->format, formats,
              "block format of a .dds / .ktx2 chain (auto: bc5 for box, bc7 for toksvig and vmf; "
              "bc5 keeps the direction only); a .dds / .ktx2 roughness chain is bc4");
    return [o] { return runMips(*o); };
}

} // namespace meso::cli
