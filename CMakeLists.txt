cmake_minimum_required(VERSION 3.25)
project(meso VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# A compiler cache, where one is installed, makes rebuilds in several checkouts cheap.
find_program(MESO_CCACHE ccache)
if(MESO_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${MESO_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${MESO_CCACHE})
endif()

option(MESO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MESO_BUILD_TESTS "Build the unit and end-to-end tests" ON)
option(MESO_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(MESO_PYTHON "Build the Python module (python/; the libraries then compile as PIC)" ON)

if(MESO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings as errors on meso's own code only (applied per target, never to dependencies).
# -Wno-restrict: GCC 12 at -O3 reports false overlaps inside std::string concatenation (GCC bug
# 105329); the warning has no true positives in meso's code to lose.
set(MESO_WARNINGS -Wall -Wextra -Wshadow -Wimplicit-fallthrough -Werror -Wno-restrict)
if(MESO_SANITIZE)
  # The sanitizers' instrumentation makes GCC 12 report false maybe-uninitialized reads inside
  # libstdc++ (std::regex, std::function); the plain build keeps the warning as an error.
  list(APPEND MESO_WARNINGS -Wno-maybe-uninitialized)
endif()

find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(glm REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)
find_package(OpenImageIO REQUIRED)
# Debian's OpenImageIO config names /usr/include/opencv4 although meso never needs OpenCV.
get_target_property(_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER _oiio_includes EXCLUDE REGEX "opencv")
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_includes}")
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(assimp REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(embree 3 REQUIRED)
find_package(glfw3 REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(FFTW3F REQUIRED IMPORTED_TARGET fftw3f)
# ASTC blocks (maps/astc.cpp) through the reference encoder; KTX2 zstd supercompression.
find_package(astcenc REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
# PNGs from other tools: one zlib stream, inflated whole at about twice zlib's speed.
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)

include(GNUInstallDirs)
enable_testing()
if(MESO_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # Paths every test binary knows (tests/support/test_environment.cpp puts them in its env).
  set(MESO_TEST_PATHS MESO_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MESO_TEST_BINARY_DIR="${PROJECT_BINARY_DIR}"
      MESO_TEST_EXE="${PROJECT_BINARY_DIR}/bin/meso")
endif()

add_subdirectory(shaders)
add_subdirectory(src/meso)
add_subdirectory(src/meso_support)
add_subdirectory(src/meso_oiio)
add_subdirectory(src/meso_assimp)
add_subdirectory(apps/meso)
include(cmake/meso_install.cmake)
# The Python module and its tests use Debian's interpreter, where NumPy, pytest and Dask live.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
if(MESO_PYTHON)
  add_subdirectory(python)
endif()
if(MESO_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(MESO_BUILD_BENCH)
  add_subdirectory(bench)
endif()
