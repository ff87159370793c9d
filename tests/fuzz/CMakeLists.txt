# libFuzzer targets for every reader meso has, built with clang under ASan + UBSan from the
# readers' own sources (not the whole of libmeso): tests/fuzz/smoke.sh builds and runs them,
# tests/fuzz/run.sh runs one for longer. Configure with clang:
#   cmake -S tests/fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang
cmake_minimum_required(VERSION 3.25)
project(meso_fuzz LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
find_program(MESO_CCACHE ccache)
if(MESO_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${MESO_CCACHE})
endif()

set(MESO_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)
# MESO_FUZZ_SANITIZERS=undefined builds without ASan, so that glibc's own heap checks
# (libc_malloc_debug.so) can watch the uninstrumented codecs: see tests/fuzz/README.md.
set(MESO_FUZZ_SANITIZERS "address,undefined" CACHE STRING "sanitizers beside libFuzzer")
set(MESO_FUZZ_FLAGS -fsanitize=fuzzer-no-link,${MESO_FUZZ_SANITIZERS} -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)

find_package(Threads REQUIRED)
find_package(glm REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(TBB REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(assimp REQUIRED)
find_package(OpenImageIO REQUIRED)
# Debian's OpenImageIO config names /usr/include/opencv4, which meso never needs.
get_target_property(_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER _oiio_includes EXCLUDE REGEX "opencv")
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_includes}")
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
find_package(astcenc REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)

# The readers and what they stand on (and the parsers of job and scene files).
add_library(meso_readers STATIC
  ${MESO_ROOT}/src/meso/core/atomic_file.cpp ${MESO_ROOT}/src/meso/core/check.cpp
  ${MESO_ROOT}/src/meso/core/huge_pages.cpp ${MESO_ROOT}/src/meso/core/image.cpp
  ${MESO_ROOT}/src/meso/core/parallel.cpp ${MESO_ROOT}/src/meso/core/result.cpp
  ${MESO_ROOT}/src/meso/core/text.cpp ${MESO_ROOT}/src/meso/mesh/mesh.cpp
  ${MESO_ROOT}/src/meso/core/system_memory.cpp
  ${MESO_ROOT}/src/meso/io/mesh/assimp_reader.cpp ${MESO_ROOT}/src/meso/io/isolation/reader_errors.cpp ${MESO_ROOT}/src/meso/io/isolation/memory_file.cpp
  ${MESO_ROOT}/src/meso/io/isolation/image_reader_process.cpp
  ${MESO_ROOT}/src/meso/io/isolation/image_stream.cpp ${MESO_ROOT}/src/meso/io/isolation/descriptor_io.cpp
  ${MESO_ROOT}/src/meso/io/mesh/gltf_reader.cpp ${MESO_ROOT}/src/meso/io/mesh/gltf_writer.cpp
  ${MESO_ROOT}/src/meso/io/mesh/glb_in_place.cpp
  ${MESO_ROOT}/src/meso/io/mapped_file.cpp ${MESO_ROOT}/src/meso/io/mesh/mesh_stream.cpp
  ${MESO_ROOT}/src/meso/io/mesh/mtl_reader.cpp ${MESO_ROOT}/src/meso/io/mesh/obj_reader.cpp
  ${MESO_ROOT}/src/meso/io/mesh/obj_chunk.cpp
  ${MESO_ROOT}/src/meso/io/mesh/ply_reader.cpp ${MESO_ROOT}/src/meso/io/mesh/ply_header.cpp
  ${MESO_ROOT}/src/meso/io/image/png_file.cpp
  ${MESO_ROOT}/src/meso/io/image/png_strips.cpp ${MESO_ROOT}/src/meso/io/image/png_single_stream.cpp
  ${MESO_ROOT}/src/meso/io/mesh/stl_reader.cpp
  ${MESO_ROOT}/src/meso/io/isolation/module_loader.cpp ${MESO_ROOT}/src/meso_assimp/assimp_mesh.cpp
  ${MESO_ROOT}/src/meso/io/texture/dds_file.cpp ${MESO_ROOT}/src/meso/io/texture/ktx2_file.cpp
  ${MESO_ROOT}/src/meso/maps/block_compression.cpp ${MESO_ROOT}/src/meso/maps/bc4_bc5.cpp
  ${MESO_ROOT}/src/meso/maps/bc5_encode.cpp
  ${MESO_ROOT}/src/meso/maps/bc7_decode.cpp ${MESO_ROOT}/src/meso/maps/bc7_encode.cpp
  ${MESO_ROOT}/src/meso/maps/bc7_mode6_encode.cpp ${MESO_ROOT}/src/meso/maps/bc7_partitions.cpp
  ${MESO_ROOT}/src/meso/maps/bc1_bc3.cpp ${MESO_ROOT}/src/meso/maps/bc1_bc3_encode.cpp
  ${MESO_ROOT}/src/meso/maps/bc6h.cpp ${MESO_ROOT}/src/meso/maps/bc6h_encode.cpp
  ${MESO_ROOT}/src/meso/maps/astc.cpp
  ${MESO_ROOT}/src/meso/io/texture/block_texture.cpp
  ${MESO_ROOT}/src/meso/maps/normal_map_detect.cpp
  ${MESO_ROOT}/src/meso/core/job_fields.cpp ${MESO_ROOT}/src/meso/jobs/bake_job_fields.cpp
  ${MESO_ROOT}/src/meso/jobs/option_names.cpp ${MESO_ROOT}/src/meso/maps/encoding.cpp
  ${MESO_ROOT}/src/meso/maps/dither.cpp ${MESO_ROOT}/src/meso/maps/octahedral.cpp
  ${MESO_ROOT}/src/meso/bake/bake_maps.cpp ${MESO_ROOT}/src/meso/bake/bake_outputs.cpp
  ${MESO_ROOT}/src/meso/render/scene_file.cpp)
target_include_directories(meso_readers PUBLIC ${MESO_ROOT}/src)
target_include_directories(meso_readers SYSTEM PRIVATE ${TINYGLTF_INCLUDE_DIR})
target_compile_definitions(meso_readers PUBLIC GLM_FORCE_XYZW_ONLY MESO_VERSION="fuzz")
target_compile_options(meso_readers PRIVATE ${MESO_FUZZ_FLAGS})
target_link_libraries(meso_readers PUBLIC glm::glm fmt::fmt nlohmann_json::nlohmann_json TBB::tbb
  Threads::Threads PRIVATE PNG::PNG ZLIB::ZLIB assimp::assimp astcenc::astcenc PkgConfig::ZSTD PkgConfig::DEFLATE)

# readImage and the OpenImageIO module's source, for fuzz_images only: the other targets would
# otherwise load OpenImageIO's ~260 shared libraries at every start.
add_library(meso_images STATIC
  ${MESO_ROOT}/src/meso/io/image/image_io.cpp ${MESO_ROOT}/src/meso/io/image/exr_header.cpp
  ${MESO_ROOT}/src/meso/io/image/oiio_backend.cpp ${MESO_ROOT}/src/meso_oiio/oiio_image_io.cpp)
target_compile_options(meso_images PRIVATE ${MESO_FUZZ_FLAGS})
target_link_libraries(meso_images PUBLIC meso_readers PRIVATE OpenImageIO::OpenImageIO)

# One target per tests/fuzz/fuzz_<reader>.cpp.
file(GLOB MESO_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(source ${MESO_FUZZ_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE ${MESO_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,${MESO_FUZZ_SANITIZERS})
  target_link_libraries(${name} PRIVATE meso_readers)
endforeach()
target_link_libraries(fuzz_images PRIVATE meso_images)
# fuzz_assimp forks a copy of itself for each run (Assimp's crashes cost one run).
target_sources(fuzz_assimp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/forked_reader.cpp)
