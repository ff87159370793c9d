// meso convert IN -o OUT: change a normal map's encoding, green convention, or space.
#include "command.h"

#include <meso/core/atomic_file.h>
#include <meso/core/progress.h>
#include <meso/maps/green_flip.h>
#include <meso/io/block_texture.h>
#include <meso/io/mesh_io.h>
#include <meso/maps/block_normal_file.h>
#include <meso/maps/map_file.h>
#include <meso/maps/space_conversion.h>
#include <meso/tangent/tangent_space.h>

#include <fmt/format.h>

namespace meso::cli {

namespace {

struct ConvertOptions {
    std::string input, output;
    std::string encoding = "same";
    std::string inputEncoding = "auto";
    std::string green = "same";
    std::string inputGreen = "auto";
    std::string dither = "none";
    std::string space;
    std::string mesh;
    std::string format = "auto";
    bool force = false;
};

// --format for .dds / .ktx2 outputs (auto: by the map's space).
std::optional<BlockFormat> blockFormatOption(const ConvertOptions& o) {
    return o.format == "auto" ? std::nullopt : parseBlockFormat(o.format);
}

// --space: object-space map → tangent-space map for the mesh's MikkTSpace frames, or back.
int runSpaceConversion(const ConvertOptions& o, NormalMapFile& file, Encoding encoding) {
    const bool toTangent = o.space == "tangent";
    const NormalMapKind expected =
        toTangent ? NormalMapKind::kObjectSpace : NormalMapKind::kTangentSpace;
    if (file.guess.kind != expected && !o.force)
        return reportError(
            inputError(o.input, std::string("looks like ") + toString(file.guess.kind) +
                                    "; --space " + o.space + " converts " +
                                    (toTangent ? "an object-space" : "a tangent-space") +
                                    " map (--force to convert anyway)"));
    Result<Mesh> mesh = readMesh(o.mesh);
    if (!mesh) return reportError(mesh.error());
    if (!mesh->hasUvs()) return reportError(inputError(o.mesh, "mesh has no UVs"));
    Result<Mesh> framed = withTangents(*mesh, TangentMethod::kMikkTSpace, 0, o.mesh);
    if (!framed) return reportError(framed.error());
    Progress progress("convert", 3, "steps");
    const Image& in = file.normals;
    const TexelCoverage coverage = rasterizeUvTexels(*framed, 0, in.width(), in.height());
    if (coverage.coveredCount() == 0)
        return reportError(inputError(o.mesh, "its UVs cover no texel of the map"));
    progress.advance(1);
    GreenConvention green = GreenConvention::kUnknown;
    Image out;
    if (toTangent) {
        green = o.green == "dx" ? GreenConvention::kDirectX : GreenConvention::kOpenGl;
        out = objectToTangentSpace(in, *framed, coverage);
        if (green == GreenConvention::kDirectX) flipGreen(out);
    } else {
        GreenConvention from = o.inputGreen != "auto" ? *parseGreen(o.inputGreen) : file.green;
        if (from == GreenConvention::kUnknown) {
            warn("'" + o.input + "': green convention unknown, assuming gl (set --input-y)");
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
    if (Status s = isBlockTextureExtension(o.output)
                       ? writeBlockNormalMap(o.output, out, blockFormatOption(o), green, metadata)
                       : writeNormalMapFile(o.output,
                                            encodeNormalMap(out, encoding, *parseDither(o.dither)),
                                            encoding, green, metadata);
        !s)
        return reportError(s.error());
    progress.advance(1);
    if (share < 1.0)
        warn(fmt::format("the mesh's UVs cover {:.1f}% of the map; the rest is written flat (+Z)",
                         100 * share));
    return 0;
}

int runConvert(const ConvertOptions& o) {
    std::vector<std::string> inputs = {o.input};
    if (!o.mesh.empty()) inputs.push_back(o.mesh);
    const std::string outputs[] = {o.output};
    if (Status s = checkOutputs(outputs, inputs); !s) return reportError(s.error());
    if (o.space.empty() != o.mesh.empty())
        return reportError({{}, {}, "--space and --mesh go together", ExitCode::kUsage});
    Result<NormalMapFile> file = readNormalMapFile(
        o.input, o.inputEncoding == "auto" ? std::nullopt : parseEncoding(o.inputEncoding));
    if (!file) return reportError(file.error());
    const Encoding encoding =
        o.encoding == "same" ? decodingEncoding(file->encoding) : *parseEncoding(o.encoding);
    const bool blockOutput = isBlockTextureExtension(o.output);
    if (o.format != "auto" && !blockOutput)
        return reportError({o.output,
                            {},
                            "--format " + o.format + " needs a .dds or .ktx2 output",
                            ExitCode::kUsage});
    if (!blockOutput)
        if (Status s = checkEncodingFile(o.output, encoding); !s) return reportError(s.error());
    const bool tangentOut =
        o.space.empty() ? file->guess.kind == NormalMapKind::kTangentSpace : o.space == "tangent";
    if (blockOutput && (o.format == "bc5" || (o.format == "auto" && o.space.empty())) &&
        !tangentOut && !o.force)
        return reportError({o.input,
                            {},
                            std::string("bc5 holds tangent-space normal maps, and this map is "
                                        "not one (it looks like: ") +
                                toString(file->guess.kind) +
                                "); use --format bc7, or --force to store its x and y anyway",
                            ExitCode::kUsage});

    if (!o.space.empty()) return runSpaceConversion(o, *file, encoding);
    GreenConvention from = GreenConvention::kUnknown;
    if (o.inputGreen != "auto") {
        from = *parseGreen(o.inputGreen);
    } else if (file->green != GreenConvention::kUnknown) {
        from = file->green;
        if (!file->greenStated && o.green != "same")
            warn(fmt::format("'{}': green convention guessed as {} (confidence {:.2f}); set "
                             "--input-y to override",
                             o.input, toString(from), file->guess.greenConfidence));
    } else if (o.green != "same") {
        return reportError(inputError(o.input, "green convention unknown (no meso:green "
                                               "metadata, no confident guess): set --input-y"));
    }
    const GreenConvention to = o.green == "same" ? from : *parseGreen(o.green);

    Progress progress("convert", 2, "steps");
    const bool flip = from != GreenConvention::kUnknown && to != from;
    if (blockOutput) {
        if (flip) flipGreen(file->normals);
        progress.advance(1);
        if (Status s = writeBlockNormalMap(o.output, file->normals, blockFormatOption(o), to); !s)
            return reportError(s.error());
        progress.advance(1);
        return 0;
    }
    Image codes;
    if (encoding == decodingEncoding(file->encoding) && !file->codes.empty()) {
        // Same encoding: work on the codes, so that an unchanged map keeps its bits exactly.
        codes = std::move(file->codes);
        if (flip) flipGreenCodes(codes, encoding);
    } else {
        if (flip) flipGreen(file->normals);
        codes = encodeNormalMap(file->normals, encoding, *parseDither(o.dither));
    }
    progress.advance(1);
    if (Status s = writeNormalMapFile(o.output, codes, encoding, to); !s)
        return reportError(s.error());
    progress.advance(1);
    return 0;
}

} // namespace

RunCommand addConvertCommand(CLI::App& parent, const GlobalOptions&) {
    auto o = std::make_shared<ConvertOptions>();
    CLI::App* sub = parent.add_subcommand(
        "convert", "change a normal map's encoding, green convention or space");
    sub->add_option("input", o->input, "normal map")->required();
    sub->add_option("-o,--output", o->output, "output normal map")->required();
    std::vector<std::string> out = encodingNames(), in = encodingNames();
    out.insert(out.begin(), "same");
    in.insert(in.begin(), "auto");
    addChoice(*sub, "--encoding", o->encoding, out, "output encoding (same: the input's)");
    addChoice(*sub, "--input-encoding", o->inputEncoding, in,
              "input encoding (auto: meso:encoding metadata, else by channels and depth)");
    addChoice(*sub, "--y", o->green, {"same", "gl", "dx"},
              "output green convention; differs from the input's: green is flipped");
    addChoice(*sub, "--input-y", o->inputGreen, {"auto", "gl", "dx"},
              "input green convention (auto: meso:green metadata, else guessed)");
    addChoice(*sub, "--dither", o->dither, {"none", "ordered", "blue-noise"},
              "dithering of 8-bit encodings");
    addChoice(*sub, "--space", o->space, {"object", "tangent"},
              "output space (needs --mesh): tangent (from an object-space map) or object");
    sub->add_option("--mesh", o->mesh, "mesh whose MikkTSpace frames define tangent space");
    std::vector<std::string> formats = blockFormatNames();
    formats.insert(formats.begin(), "auto");
    addChoice(*sub, "--format", o->format, formats,
              "block format of a .dds / .ktx2 output (auto: bc5 for tangent space, bc7 for "
              "object space)");
    sub->add_flag("--force", o->force, "convert maps that do not look like the expected space");
    return [o] { return runConvert(*o); };
}

} // namespace meso::cli
