// The Python module `meso`: the library (not the command line) for pipeline scripts. Images are
// NumPy float32 arrays (height, width, channels); each call releases the GIL while it works;
// meso's errors arrive as meso.Error subclasses carrying the error line and its class.
#include "bindings.h"

#include <meso/jobs/bake_job.h>
#include <meso/core/job_fields.h>
#include <meso/core/result.h>
#include <meso/io/image/image_io.h>
#include <meso/jobs/batch_manifest.h>
#include <meso/maps/height_to_normal.h>

#include <pybind11/stl.h>

#include <filesystem>

namespace meso::python {

Exceptions& exceptions() {
    static Exceptions* e = new Exceptions; // lives as long as the interpreter's module
    return *e;
}

[[noreturn]] void raise(const meso::Error& error) {
    const Exceptions& e = exceptions();
    py::object type = e.failure;
    switch (error.kind) {
    case meso::ErrorKind::kUsage: type = e.usage; break;
    case meso::ErrorKind::kInput: type = e.input; break;
    case meso::ErrorKind::kOutput: type = e.output; break;
    case meso::ErrorKind::kMissingFeature: type = e.missingFeature; break;
    default: break;
    }
    PyErr_SetObject(type.ptr(), py::str(error.message()).ptr());
    throw py::error_already_set();
}

Array toArray(const meso::Image& image) {
    Array array(
        {py::ssize_t(image.height()), py::ssize_t(image.width()), py::ssize_t(image.channels())});
    std::copy(image.data(), image.data() + image.pixelCount() * size_t(image.channels()),
              array.mutable_data());
    return array;
}

meso::Image fromArray(const Array& array) {
    if (array.ndim() != 2 && array.ndim() != 3)
        raise(meso::usageError("an image is an array of (height, width) or (height, width, "
                               "channels)"));
    const int channels = array.ndim() == 3 ? int(array.shape(2)) : 1;
    if (array.shape(0) < 1 || array.shape(1) < 1 || channels < 1 || channels > 4)
        raise(meso::usageError("an image needs at least 1×1 texels and 1 to 4 channels"));
    meso::Image image(int(array.shape(1)), int(array.shape(0)), channels);
    std::copy(array.data(), array.data() + array.size(), image.data());
    return image;
}

py::object jsonToPython(const nlohmann::json& j) {
    return py::module_::import("json").attr("loads")(j.dump());
}
nlohmann::json pythonToJson(const py::handle& object) {
    const std::string text = py::str(py::module_::import("json").attr("dumps")(object));
    return nlohmann::json::parse(text);
}

} // namespace meso::python

using namespace meso::python;

PYBIND11_MODULE(_meso, m) {
    m.doc() = "meso: surface mesostructure maps (normal, height, AO) as NumPy arrays";
    Exceptions& e = exceptions();
    e.base = py::reinterpret_borrow<py::object>(PyErr_NewExceptionWithDoc(
        "meso.Error", "a meso error; str() is its one-line message", PyExc_RuntimeError, nullptr));
    const auto sub = [&](const char* name, const char* doc) {
        return py::reinterpret_steal<py::object>(
            PyErr_NewExceptionWithDoc(name, doc, e.base.ptr(), nullptr));
    };
    e.usage = sub("meso.UsageError", "a bad option or value (the command's exit code 2)");
    e.input = sub("meso.InputError", "an input is missing, unreadable or invalid (exit code 3)");
    e.output = sub("meso.OutputError", "an output cannot be written (exit code 4)");
    e.missingFeature = sub("meso.MissingFeatureError", "the machine lacks a feature (exit 5)");
    e.failure = sub("meso.FailureError", "the work ran but its result is refused (exit 1)");
    m.attr("Error") = e.base;
    m.attr("UsageError") = e.usage;
    m.attr("InputError") = e.input;
    m.attr("OutputError") = e.output;
    m.attr("MissingFeatureError") = e.missingFeature;
    m.attr("FailureError") = e.failure;
    m.attr("__version__") = MESO_VERSION;

    m.def(
        "read_image",
        [](const std::string& path) {
            meso::Result<meso::LoadedImage> loaded = [&] {
                py::gil_scoped_release release;
                return meso::readImage(path);
            }();
            return toArray(unwrap(std::move(loaded)).image);
        },
        py::arg("path"),
        "Reads an image file (PNG, EXR, TIFF, ...) as float32 (height, width, channels), "
        "integer codes scaled to [0, 1].");

    m.def(
        "read_image_bytes",
        [](const py::bytes& data, const std::string& name) {
            const std::string bytes = data;
            meso::Result<meso::LoadedImage> loaded = [&] {
                py::gil_scoped_release release;
                return meso::readImageBytes(
                    {reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size()}, name);
            }();
            return toArray(unwrap(std::move(loaded)).image);
        },
        py::arg("data"), py::arg("name") = "<bytes>",
        "read_image of an image file's bytes held in memory (PNG, JPEG, EXR, TIFF, DDS, KTX2, "
        "told by their signature); `name` names it in errors. Nothing is written to disk.");

    m.def(
        "height_to_normal",
        [](const Array& height, const std::string& filter, const std::string& wrap,
           const std::string& y, double heightScale) {
            meso::HeightToNormalSettings settings;
            std::optional<meso::DerivativeFilter> f = meso::parseDerivativeFilter(filter);
            if (!f) raise(meso::usageError("filter is central, sobel or scharr, not " + filter));
            if (wrap != "repeat" && wrap != "clamp")
                raise(meso::usageError("wrap is repeat or clamp, not " + wrap));
            if (y != "gl" && y != "dx") raise(meso::usageError("y is gl or dx, not " + y));
            settings.filter = *f;
            settings.wrap = wrap == "clamp" ? meso::EdgeWrap::kClamp : meso::EdgeWrap::kRepeat;
            settings.green =
                y == "dx" ? meso::GreenConvention::kDirectX : meso::GreenConvention::kOpenGl;
            settings.heightScaleTexels = heightScale;
            const meso::Image image = fromArray(height);
            meso::Image normals;
            {
                py::gil_scoped_release release;
                normals = meso::heightToNormals(image, settings);
            }
            return toArray(normals);
        },
        py::arg("height"), py::arg("filter") = "central", py::arg("wrap") = "repeat",
        py::arg("y") = "gl", py::arg("height_scale") = 4.0,
        "Unit tangent-space normals (height, width, 3) of a height map (channel 0), as "
        "`meso height2normal` computes them before encoding (height_scale: texels per value 1).");

    m.def(
        "run_job",
        [](const py::dict& job, const std::string& baseDir) {
            const nlohmann::json json = pythonToJson(job);
            meso::Result<meso::BatchJob> parsed =
                meso::parseBatchJob(json, "job", std::filesystem::absolute(baseDir).string());
            const meso::BatchJob batchJob = unwrap(std::move(parsed));
            meso::Result<meso::JobResult> result = [&] {
                py::gil_scoped_release release;
                return batchJob.run({});
            }();
            return unwrap(std::move(result)).outputs;
        },
        py::arg("job"), py::arg("base_dir") = ".",
        "Runs one job of a batch manifest, e.g. {'command': 'height2normal', 'input': 'h.png', "
        "'output': 'n.png', 'filter': 'sobel'} (keys: the subcommand's long flags; relative "
        "paths against base_dir). Returns the files written; they equal the command's bytes.");

    m.def(
        "read_manifest",
        [](const std::string& path) {
            meso::Result<std::vector<meso::BatchJob>> jobs = [&] {
                py::gil_scoped_release release;
                return meso::readBatchManifest(path);
            }();
            py::list list;
            for (const meso::BatchJob& job : unwrap(std::move(jobs))) {
                nlohmann::json j = job.options;
                j["command"] = job.command;
                list.append(jsonToPython(j));
            }
            return list;
        },
        py::arg("path"),
        "The jobs of a batch manifest as dicts with absolute paths, checked as `meso batch` "
        "checks them; each runs with run_job.");

    m.def(
        "bake",
        [](const py::dict& job, const std::string& baseDir) {
            meso::BakeJob bake;
            if (meso::Status s = meso::applyJobJson(bake, pythonToJson(job), meso::bakeJobFields(),
                                                    "bake", std::filesystem::absolute(baseDir));
                !s)
                raise(s.error());
            // Nothing is written; the name only gives the maps their usual names.
            if (bake.output.empty()) bake.output = "bake.exr";
            meso::RunBakeOptions options;
            options.writeFiles = false;
            options.keepImages = true;
            meso::Result<meso::BakeJobResult> result = [&] {
                py::gil_scoped_release release;
                return meso::runBakeJob(bake, options);
            }();
            py::dict maps;
            for (const meso::BakedImage& baked : unwrap(std::move(result)).images) {
                std::string key = baked.pack.empty() ? meso::toString(baked.map) : baked.pack;
                if (baked.udimTile >= 0) key += "." + std::to_string(baked.udimTile);
                maps[py::str(key)] = toArray(baked.image);
            }
            return maps;
        },
        py::arg("job"), py::arg("base_dir") = ".",
        "Bakes in memory (nothing touches disk): `job` holds `meso bake`'s long flags as keys "
        "(high, low, map, size, samples, pack, preset, ...). Returns {map name: float32 array} "
        "as written before quantization, the floats `meso bake --bits 32` writes ('normal.1001' "
        "per UDIM tile), with every map a pack reads and each packed file by its name ('orm', "
        "or a preset's file suffix such as 'ORM').");

    bindMaps(m);
    bindMeshes(m);
}
