// What the Python module's binding files share: meso's errors as Python exceptions, images as
// NumPy float32 arrays (height, width, channels), JSON across the boundary.
#pragma once

#include <meso/core/image.h>
#include <meso/core/result.h>

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace meso::python {

namespace py = pybind11;

using Array = py::array_t<float, py::array::c_style | py::array::forcecast>;

// meso.Error and one subclass per exit code class, made once at import.
struct Exceptions {
    py::object base, usage, input, output, missingFeature, failure;
};
Exceptions& exceptions();

[[noreturn]] void raise(const Error& error);

template <class T>
T unwrap(Result<T>&& result) {
    if (!result) raise(result.error());
    return std::move(result).value();
}
inline void check(const Status& status) {
    if (!status) raise(status.error());
}

Array toArray(const Image& image);
Image fromArray(const Array& array);

py::object jsonToPython(const nlohmann::json& j);
nlohmann::json pythonToJson(const py::handle& object);

// The bindings of maps (python/maps_bindings.cpp) and meshes (python/mesh_bindings.cpp).
void bindMaps(py::module_& m);
void bindMeshes(py::module_& m);

} // namespace meso::python
