// Meshes as dicts of NumPy arrays: {'positions': (n, 3) float32, 'normals': (n, 3),
// 'uvs': [(n, 2), ...] one per UV set (v up, as meso keeps them), 'tangents': (n, 4) with w the
// handedness, 'indices': (t, 3) uint32 counter-clockwise}; keys a mesh lacks are absent.
#include "bindings.h"

#include <meso/io/mesh/gltf_writer.h>
#include <meso/io/mesh/mesh_io.h>
#include <meso/maps/space_conversion.h>
#include <meso/tangent/tangent_space.h>

#include <glm/glm.hpp>
#include <pybind11/stl.h>

#include <cstring>
#include <string>
#include <vector>

namespace meso::python {

namespace {

template <class Vec>
py::array_t<float> vectors(const std::vector<Vec>& values) {
    constexpr int kLength = Vec::length();
    py::array_t<float> array({py::ssize_t(values.size()), py::ssize_t(kLength)});
    if (!values.empty())
        std::memcpy(array.mutable_data(), &values[0][0], values.size() * sizeof(Vec));
    return array;
}

// (n, k) float32 of any float dtype, as n vectors; a usage error naming `key` otherwise.
template <class Vec>
std::vector<Vec> vectorsOf(const py::dict& mesh, const char* key) {
    constexpr int kLength = Vec::length();
    const Array array = py::cast<Array>(mesh[key]);
    if (array.ndim() != 2 || array.shape(1) != kLength)
        raise(usageError(std::string("mesh['") + key + "'] must be an array of (n, " +
                         std::to_string(kLength) + ")"));
    std::vector<Vec> values(size_t(array.shape(0)));
    if (!values.empty()) std::memcpy(&values[0][0], array.data(), values.size() * sizeof(Vec));
    return values;
}

py::dict toDict(const Mesh& mesh) {
    py::dict out;
    out["positions"] = vectors(mesh.positions);
    if (mesh.hasNormals()) out["normals"] = vectors(mesh.normals);
    py::list uvs;
    for (const std::vector<glm::vec2>& set : mesh.uvSets) uvs.append(vectors(set));
    if (mesh.hasUvs()) out["uvs"] = uvs;
    if (mesh.hasTangents()) out["tangents"] = vectors(mesh.tangents);
    py::array_t<uint32_t> indices({py::ssize_t(mesh.triangleCount()), py::ssize_t(3)});
    if (!mesh.indices.empty())
        std::memcpy(indices.mutable_data(), mesh.indices.data(), mesh.indices.size() * 4);
    out["indices"] = indices;
    return out;
}

Mesh fromDict(const py::dict& dict) {
    Mesh mesh;
    if (!dict.contains("positions") || !dict.contains("indices"))
        raise(usageError("a mesh needs 'positions' and 'indices'"));
    mesh.positions = vectorsOf<glm::vec3>(dict, "positions");
    if (dict.contains("normals")) mesh.normals = vectorsOf<glm::vec3>(dict, "normals");
    if (dict.contains("tangents")) mesh.tangents = vectorsOf<glm::vec4>(dict, "tangents");
    if (dict.contains("uvs"))
        for (const py::handle set : py::cast<py::list>(dict["uvs"])) {
            py::dict one;
            one["uv"] = set;
            mesh.uvSets.push_back(vectorsOf<glm::vec2>(one, "uv"));
        }
    const auto indices =
        py::cast<py::array_t<uint32_t, py::array::c_style | py::array::forcecast>>(dict["indices"]);
    if (indices.ndim() != 2 || indices.shape(1) != 3)
        raise(usageError("mesh['indices'] must be an array of (t, 3)"));
    mesh.indices.assign(indices.data(), indices.data() + indices.size());
    check(validateMesh(mesh, "mesh"));
    return mesh;
}

} // namespace

void bindMeshes(py::module_& m) {
    m.def(
        "read_mesh",
        [](const std::string& path) {
            Result<Mesh> mesh = [&] {
                py::gil_scoped_release release;
                return readMesh(path);
            }();
            return toDict(unwrap(std::move(mesh)));
        },
        py::arg("path"),
        "Reads OBJ, PLY, STL, glTF / GLB (and, through Assimp, FBX, DAE, ...) as a dict of "
        "arrays: positions, normals, uvs (a list, one per set), tangents, indices (t, 3).");

    m.def(
        "read_mesh_bytes",
        [](const py::bytes& data, const std::string& format, const std::string& name) {
            const std::string bytes = data; // a copy the reader may use without the GIL
            Result<Mesh> mesh = [&] {
                py::gil_scoped_release release;
                return readMeshBytes(bytes, format, name);
            }();
            return toDict(unwrap(std::move(mesh)));
        },
        py::arg("data"), py::arg("format"), py::arg("name") = "<bytes>",
        "read_mesh of a file's bytes held in memory, its format named by extension ('ply', "
        "'.glb', 'fbx', ...); `name` names it in errors.");

    m.def(
        "write_mesh",
        [](const std::string& path, const py::dict& dict) {
            const Mesh mesh = fromDict(dict);
            Status written;
            {
                py::gil_scoped_release release;
                written = writeGltf(path, mesh);
            }
            check(written);
        },
        py::arg("path"), py::arg("mesh"),
        "Writes a mesh dict as .gltf or .glb (atomically), normals and tangents where it has "
        "them.");

    m.def(
        "tangents",
        [](const py::dict& dict, const std::string& method, int uvSet) {
            if (method != "mikktspace" && method != "lengyel")
                raise(usageError("method is mikktspace or lengyel, not " + method));
            const Mesh mesh = fromDict(dict);
            Result<Mesh> out = [&] {
                py::gil_scoped_release release;
                return withTangents(mesh,
                                    method == "mikktspace" ? TangentMethod::kMikkTSpace
                                                           : TangentMethod::kLengyel,
                                    uvSet, "mesh");
            }();
            return toDict(unwrap(std::move(out)));
        },
        py::arg("mesh"), py::arg("method") = "mikktspace", py::arg("uv_set") = 0,
        "The mesh with per-vertex tangents (MikkTSpace by default, as `meso tangents`): "
        "vertices are split only where their corners' tangents differ, so the result may have "
        "more vertices; normals are computed where the mesh has none.");

    m.def(
        "convert_space",
        [](const Array& normals, const py::dict& dict, const std::string& to) {
            if (to != "object" && to != "tangent")
                raise(usageError("to is object or tangent, not " + to));
            const Image in = fromArray(normals);
            if (in.channels() < 3) raise(usageError("normals need three channels"));
            const Mesh mesh = fromDict(dict);
            if (!mesh.hasUvs()) raise(usageError("the mesh has no UVs"));
            Result<Mesh> framed = [&] {
                py::gil_scoped_release release;
                return withTangents(mesh, TangentMethod::kMikkTSpace, 0, "mesh");
            }();
            const Mesh frames = unwrap(std::move(framed));
            Image out;
            size_t covered = 0;
            {
                py::gil_scoped_release release;
                const TexelCoverage coverage =
                    rasterizeUvTexels(frames, 0, in.width(), in.height());
                covered = coverage.coveredCount();
                if (covered > 0)
                    out = to == "object" ? tangentToObjectSpace(in, frames, coverage)
                                         : objectToTangentSpace(in, frames, coverage);
            }
            if (covered == 0) raise(inputError("mesh", "its UVs cover no texel of the map"));
            return toArray(out);
        },
        py::arg("normals"), py::arg("mesh"), py::arg("to") = "object",
        "Unit normals (height, width, 3) from tangent space to object space (to='object') or "
        "back (to='tangent') through the mesh's MikkTSpace frames, as `meso convert --space "
        "--mesh` does; tangent-space normals are +Y (OpenGL): flip_green a DirectX map first. "
        "Texels the UVs do not cover come back as the command writes them.");
}

} // namespace meso::python
