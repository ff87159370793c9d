# libmeso: one static library per module (src/meso/<module>/), each linking only the modules
# under it in the README's graph, and the umbrella target `meso` that the front ends link.
# A new algorithm is a new .cpp in its module (picked up by the glob), its unit tests a
# *_test.cpp beside it. tests/cli/module_includes.sh checks every #include <meso/...> against
# the graph written here (build/module_graph.txt), so a new include cannot break the layering.

set(MESO_MODULES "" CACHE INTERNAL "")

# meso_module(NAME DEPS <modules> PRIVATE_LIBS <targets> PUBLIC_LIBS <targets>)
# Builds meso_<NAME> from <NAME>/*.cpp (tests excluded). Module dependencies are PUBLIC since
# the modules' headers include each other's; outside libraries are PRIVATE unless listed public.
function(meso_module name)
  cmake_parse_arguments(M "" "" "DEPS;PRIVATE_LIBS;PUBLIC_LIBS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  list(FILTER sources EXCLUDE REGEX "_test\\.cpp$")
  add_library(meso_${name} STATIC ${sources})
  # The Python module links these archives into a shared object (MESO_PYTHON).
  set_target_properties(meso_${name} PROPERTIES POSITION_INDEPENDENT_CODE ${MESO_PYTHON})
  # Inside the build: the sources and the public headers; installed: the prefix's include/
  # (the public headers and the private ones they need, see meso_install_headers).
  target_include_directories(meso_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_options(meso_${name} PRIVATE ${MESO_WARNINGS})
  target_compile_definitions(meso_${name} PUBLIC GLM_FORCE_XYZW_ONLY MESO_VERSION="${PROJECT_VERSION}")
  list(TRANSFORM M_DEPS PREPEND meso_ OUTPUT_VARIABLE dep_targets)
  target_link_libraries(meso_${name} PUBLIC ${dep_targets} ${M_PUBLIC_LIBS} PRIVATE ${M_PRIVATE_LIBS})
  set(MESO_MODULES ${MESO_MODULES} ${name} CACHE INTERNAL "")
  set(MESO_MODULE_DEPS_${name} ${M_DEPS} CACHE INTERNAL "")
endfunction()

meso_module(core PUBLIC_LIBS glm::glm fmt::fmt nlohmann_json::nlohmann_json TBB::tbb Threads::Threads)
meso_module(mesh DEPS core)
meso_module(tangent DEPS mesh core)
meso_module(maps DEPS tangent mesh core PRIVATE_LIBS PkgConfig::FFTW3F astcenc::astcenc)
meso_module(filter DEPS core)
meso_module(displace DEPS mesh core)
meso_module(io DEPS maps filter mesh core
  PRIVATE_LIBS PNG::PNG ZLIB::ZLIB PkgConfig::ZSTD PkgConfig::DEFLATE ${CMAKE_DL_LIBS})
meso_module(bake DEPS maps tangent mesh core PRIVATE_LIBS embree)
meso_module(jobs DEPS bake io maps filter tangent mesh core)
meso_module(render DEPS io maps filter displace tangent mesh core
  PRIVATE_LIBS PkgConfig::EPOXY glfw meso_shaders)

target_include_directories(meso_io SYSTEM PRIVATE ${TINYGLTF_INCLUDE_DIR})
# Where the build tree keeps the OpenImageIO module (io/image/oiio_backend.h), for test and bench
# programs that do not sit in bin/.
target_compile_definitions(meso_io PRIVATE
  MESO_OIIO_MODULE_BUILD_PATH="${PROJECT_BINARY_DIR}/lib/meso/meso_oiio.so"
  MESO_IMAGE_READER_BUILD_PATH="${PROJECT_BINARY_DIR}/lib/meso/meso-image-reader"
  MESO_ASSIMP_MODULE_BUILD_PATH="${PROJECT_BINARY_DIR}/lib/meso/meso_assimp.so")
# Every program that links the io module may load them (io/isolation/module_loader.h).
add_dependencies(meso_io meso_oiio meso_assimp)
# The baker's lane-parallel ray and shading loops call sqrt; without errno the compiler turns
# them into SIMD square roots (results are the same correctly rounded values). They are built
# per vector width (core/simd_clones.h), with no fused multiply-adds so every width agrees.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/bake/packet_rays.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bake/packet_shading.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bake/ray_directions.cpp
  PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-ffp-contract=off")
# The BC1 / BC3 and BC5 encoders' lane loops, built per vector width as well (selects and
# divisions vectorized as the texel sampler's are, sqrt as the baker's); the loops GCC leaves
# scalar by itself are marked `omp simd` (MESO_OPENMP_SIMD: the flag that honours them is set).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/maps/bc1_bc3_encode.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/maps/bc5_encode.cpp
  PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-ffp-contract=off;-fopenmp-simd"
  COMPILE_DEFINITIONS MESO_OPENMP_SIMD)
# The texel sampler's weight loops select and divide without branches; GCC vectorizes them only
# when comparisons and divisions may not raise floating-point exceptions (values are unchanged).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/bake/texel_sampler.cpp
  PROPERTIES COMPILE_OPTIONS -fno-trapping-math)

# The umbrella: every module, for the command line, the viewer and the Python module.
add_library(meso INTERFACE)
list(TRANSFORM MESO_MODULES PREPEND meso_ OUTPUT_VARIABLE _all_modules)
target_link_libraries(meso INTERFACE ${_all_modules})

# The graph as the include check reads it: one line per module, "name: deps...".
set(_graph "")
foreach(m ${MESO_MODULES})
  string(REPLACE ";" " " _deps "${MESO_MODULE_DEPS_${m}}")
  string(APPEND _graph "${m}: ${_deps}\n")
endforeach()
file(WRITE ${PROJECT_BINARY_DIR}/module_graph.txt "${_graph}")

if(MESO_BUILD_TESTS)
  file(GLOB_RECURSE MESO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp
    ${PROJECT_SOURCE_DIR}/src/meso_support/*_test.cpp)
  add_executable(meso_unit_tests ${MESO_TEST_SOURCES})
  target_include_directories(meso_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_options(meso_unit_tests PRIVATE ${MESO_WARNINGS})
  # Assimp directly too: mesh_io_test writes FBX files with Assimp's exporter; astc_test and
  # ktx2_file_test call astcenc and zstd as the references they compare against.
  target_link_libraries(meso_unit_tests PRIVATE meso meso_support meso_test_support GTest::gtest_main
    PkgConfig::EPOXY ZLIB::ZLIB assimp::assimp astcenc::astcenc PkgConfig::ZSTD)
  target_compile_definitions(meso_unit_tests PRIVATE
    MESO_TEST_IMAGE_READER="${PROJECT_BINARY_DIR}/tests/bin/meso-image-reader-test")
  add_dependencies(meso_unit_tests meso-image-reader-test)
  gtest_discover_tests(meso_unit_tests DISCOVERY_TIMEOUT 60)
endif()
