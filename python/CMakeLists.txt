# The Python module `meso` (pybind11 and NumPy from Debian), built into build/python/meso so
# that PYTHONPATH=build/python imports it. It links only the modules it calls (not render).
find_package(Python3 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "meso Python module: skipped (needs pybind11-dev and python3-dev)")
  return()
endif()
pybind11_add_module(meso_python MODULE meso_module.cpp maps_bindings.cpp mesh_bindings.cpp)
set_target_properties(meso_python PROPERTIES OUTPUT_NAME _meso
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/meso)
target_compile_options(meso_python PRIVATE ${MESO_WARNINGS})
target_link_libraries(meso_python PRIVATE meso_jobs)
configure_file(meso/__init__.py ${PROJECT_BINARY_DIR}/python/meso/__init__.py COPYONLY)
set(MESO_PYTHON_BUILT ON PARENT_SCOPE)
