#include <meso_support/tangent/reference_runner.h>

#include <meso/core/check.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace meso {

namespace fs = std::filesystem;

CornerSoup toCornerSoup(const TangentMeshView& mesh) {
    MESO_CHECK(mesh.faceSizes.empty(), "the reference takes triangles only");
    CornerSoup soup;
    soup.positions.resize(mesh.indices.size());
    soup.normals.resize(mesh.indices.size());
    soup.uvs.resize(mesh.indices.size());
    for (size_t c = 0; c < mesh.indices.size(); ++c) {
        const uint32_t v = mesh.indices[c];
        soup.positions[c] = mesh.positions[v];
        soup.normals[c] = mesh.normals[v];
        soup.uvs[c] = mesh.uvs[v];
    }
    return soup;
}

std::string mikkTSpaceReferenceMissing(const std::string& referenceDir) {
    if (std::system("node --version > /dev/null 2>&1") != 0) return "node is not installed";
    if (!fs::exists(fs::path(referenceDir) / "node_modules" / "mikktspace" / "package.json"))
        return "npm package mikktspace missing in " + referenceDir + " (run npm ci there)";
    if (!fs::exists(fs::path(referenceDir) / "mikktspace_reference.js"))
        return "mikktspace_reference.js missing in " + referenceDir;
    return {};
}

Result<ReferenceRun> runMikkTSpaceReference(std::span<const CornerSoup> meshes,
                                            const std::string& referenceDir,
                                            const std::string& scratchDir) {
    fs::create_directories(scratchDir);
    const std::string in = (fs::path(scratchDir) / "mikktspace_in.bin").string();
    const std::string out = (fs::path(scratchDir) / "mikktspace_out.bin").string();
    const std::string log = (fs::path(scratchDir) / "mikktspace_log.json").string();
    {
        std::ofstream file(in, std::ios::binary);
        auto put32 = [&](uint32_t v) { file.write(reinterpret_cast<const char*>(&v), 4); };
        put32(uint32_t(meshes.size()));
        for (const CornerSoup& m : meshes) {
            put32(uint32_t(m.positions.size()));
            file.write(reinterpret_cast<const char*>(m.positions.data()),
                       std::streamsize(12 * m.positions.size()));
            file.write(reinterpret_cast<const char*>(m.normals.data()),
                       std::streamsize(12 * m.normals.size()));
            file.write(reinterpret_cast<const char*>(m.uvs.data()),
                       std::streamsize(8 * m.uvs.size()));
        }
        if (!file) return outputError(in, "cannot write the reference's input");
    }
    const std::string command = "node '" +
                                (fs::path(referenceDir) / "mikktspace_reference.js").string() +
                                "' '" + in + "' '" + out + "' > '" + log + "'";
    if (std::system(command.c_str()) != 0)
        return Error{out, {}, "the MikkTSpace reference (node) failed", ErrorKind::kFailure};
    ReferenceRun run;
    std::ifstream file(out, std::ios::binary);
    for (const CornerSoup& m : meshes) {
        std::vector<glm::vec4> t(m.positions.size());
        file.read(reinterpret_cast<char*>(t.data()), std::streamsize(16 * t.size()));
        if (!file)
            return Error{out, {}, "the reference's output is too short", ErrorKind::kFailure};
        run.tangents.push_back(std::move(t));
    }
    std::ifstream logFile(log);
    const nlohmann::json j = nlohmann::json::parse(logFile, nullptr, false);
    if (j.is_object() && j.contains("seconds"))
        for (const auto& s : j["seconds"]) run.seconds.push_back(s.get<double>());
    if (j.is_object() && j.contains("cpuSeconds"))
        for (const auto& s : j["cpuSeconds"]) run.cpuSeconds.push_back(s.get<double>());
    return run;
}

} // namespace meso
