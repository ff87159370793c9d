# libmeso: every capability, one static library. Each module is a folder; a new algorithm is
# a new .cpp in its module (picked up by the glob), its unit tests a *_test.cpp beside it.
file(GLOB_RECURSE MESO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER MESO_SOURCES EXCLUDE REGEX "_test\\.cpp$")
file(GLOB_RECURSE MESO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)

add_library(meso STATIC ${MESO_SOURCES})
target_include_directories(meso PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_include_directories(meso SYSTEM PRIVATE ${TINYGLTF_INCLUDE_DIR})
target_compile_options(meso PRIVATE ${MESO_WARNINGS})
target_compile_definitions(meso PUBLIC GLM_FORCE_XYZW_ONLY MESO_VERSION="${PROJECT_VERSION}")
# The baker's lane-parallel ray and shading loops call sqrt; without errno the compiler turns
# them into SIMD square roots (results are the same correctly rounded values). They are built
# per vector width (core/simd_clones.h), with no fused multiply-adds so every width agrees.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/bake/packet_rays.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bake/packet_shading.cpp
  PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-ffp-contract=off")
# Where the build tree keeps the OpenImageIO module (io/oiio_backend.h), for test and bench
# programs that do not sit in bin/.
target_compile_definitions(meso PRIVATE
  MESO_OIIO_MODULE_BUILD_PATH="${PROJECT_BINARY_DIR}/lib/meso/meso_oiio.so")
target_link_libraries(meso
  PUBLIC glm::glm fmt::fmt nlohmann_json::nlohmann_json TBB::tbb Threads::Threads
  PRIVATE PNG::PNG ZLIB::ZLIB ${CMAKE_DL_LIBS} assimp::assimp tinyobjloader::tinyobjloader embree
          PkgConfig::EPOXY PkgConfig::FFTW3F glfw meso_shaders)

if(MESO_BUILD_TESTS)
  add_executable(meso_unit_tests ${MESO_TEST_SOURCES} ${PROJECT_SOURCE_DIR}/tests/support/test_environment.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/test_support.cpp)
  target_include_directories(meso_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(meso_unit_tests PRIVATE ${MESO_TEST_PATHS})
  target_compile_options(meso_unit_tests PRIVATE ${MESO_WARNINGS})
  target_link_libraries(meso_unit_tests PRIVATE meso GTest::gtest_main PkgConfig::EPOXY ZLIB::ZLIB)
  gtest_discover_tests(meso_unit_tests DISCOVERY_TIMEOUT 60)
endif()
# The texel sampler's weight loops select and divide without branches; GCC vectorizes them only
# when comparisons and divisions may not raise floating-point exceptions (values are unchanged).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/bake/texel_sampler.cpp
  PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
