// meso tangents IN -o OUT.gltf|.glb [--method mikktspace|lecture] [--uv-set N]: the mesh with
// per-vertex TANGENT (MikkTSpace by default), written as glTF 2.0.
#include "command.h"

#include <meso/core/atomic_file.h>
#include <meso/core/progress.h>
#include <meso/io/gltf_writer.h>
#include <meso/io/mesh_io.h>
#include <meso/tangent/tangent_space.h>

#include <cstdio>

namespace meso::cli {

namespace {

struct TangentsOptions {
    std::string input;
    std::string output;
    std::string method = "mikktspace";
    int uvSet = 0;
};

int runTangents(const TangentsOptions& options) {
    const std::string inputs[] = {options.input};
    const std::string outputs[] = {options.output};
    if (Status s = checkOutputs(outputs, inputs); !s) return reportError(s.error());
    const TangentMethod method =
        options.method == "lecture" ? TangentMethod::kLecture : TangentMethod::kMikkTSpace;

    Progress progress("tangents", 3, "steps");
    Result<Mesh> mesh = readMesh(options.input);
    if (!mesh) return reportError(mesh.error());
    progress.advance(1);
    if (!mesh->hasUvs() && method == TangentMethod::kLecture)
        warn("'" + options.input +
             "' has no UVs: using the fallback frame (tangents that follow "
             "no texture; fine for lighting, wrong for normal maps)");
    Result<Mesh> out = withTangents(*mesh, method, options.uvSet, options.input);
    if (!out) return reportError(out.error());
    progress.advance(1);
    GltfWriteOptions write;
    write.uvSet = options.uvSet;
    if (Status s = writeGltf(options.output, *out, write); !s) return reportError(s.error());
    progress.advance(1);
    progress.finish();
    std::printf("%s: %zu triangles, %zu vertices (%zu in '%s'), tangents by %s\n",
                options.output.c_str(), out->triangleCount(), out->vertexCount(),
                mesh->vertexCount(), options.input.c_str(), toString(method));
    return 0;
}

} // namespace

RunCommand addTangentsCommand(CLI::App& parent, const GlobalOptions&) {
    auto options = std::make_shared<TangentsOptions>();
    CLI::App* sub = parent.add_subcommand(
        "tangents", "add per-vertex tangents (MikkTSpace or the lecture method), write glTF");
    sub->add_option("input", options->input, "mesh (.obj .ply .fbx .gltf .glb .stl)")->required();
    sub->add_option("-o,--output", options->output, "output .gltf or .glb")->required();
    addChoice(*sub, "--method", options->method, {"mikktspace", "lecture"},
              "mikktspace: the industry's contract (glTF, bakers); lecture: the textbook "
              "construction, with a fallback frame for meshes without UVs");
    sub->add_option("--uv-set", options->uvSet, "UV set the tangents follow (becomes TEXCOORD_0)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    return [options] { return runTangents(*options); };
}

} // namespace meso::cli
