# meso_oiio.so: the image formats meso reaches through OpenImageIO, loaded on first use
# (src/meso/io/image/oiio_backend.h), so that runs which touch only PNG files and meshes never load
# OpenImageIO's ~260 shared libraries. It carries its own copy of the few core files it uses.
add_library(meso_oiio MODULE
  oiio_image_io.cpp
  ${PROJECT_SOURCE_DIR}/src/meso/core/image.cpp
  ${PROJECT_SOURCE_DIR}/src/meso/core/result.cpp
  ${PROJECT_SOURCE_DIR}/src/meso/core/check.cpp
  ${PROJECT_SOURCE_DIR}/src/meso/core/huge_pages.cpp)
set_target_properties(meso_oiio PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/meso
  CXX_VISIBILITY_PRESET hidden)
target_include_directories(meso_oiio PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(meso_oiio PRIVATE ${MESO_WARNINGS})
target_compile_definitions(meso_oiio PRIVATE GLM_FORCE_XYZW_ONLY MESO_VERSION="${PROJECT_VERSION}")
target_link_libraries(meso_oiio PRIVATE OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json
  fmt::fmt glm::glm)

# meso-image-reader: meso's reader process (src/meso/io/isolation/image_reader_process.h), where
# the modules' parsers run: it loads meso_oiio.so at its first image and meso_assimp.so at its
# first mesh, from lib/meso/ beside it.
add_executable(meso-image-reader image_reader_main.cpp)
set_target_properties(meso-image-reader PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/meso)
target_compile_options(meso-image-reader PRIVATE ${MESO_WARNINGS})
target_compile_definitions(meso-image-reader PRIVATE GLM_FORCE_XYZW_ONLY MESO_VERSION="${PROJECT_VERSION}")
target_link_libraries(meso-image-reader PRIVATE meso_io nlohmann_json::nlohmann_json fmt::fmt
  glm::glm)
add_dependencies(meso-image-reader meso_oiio meso_assimp)
# Every program that reads images may start it.
add_dependencies(meso meso-image-reader)
# The same reader answering the tests' crash, hang and crash-on-release requests, for the unit
# tests only (never installed; the installed reader refuses those requests).
if(MESO_BUILD_TESTS)
  add_executable(meso-image-reader-test image_reader_main.cpp)
  set_target_properties(meso-image-reader-test PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests/bin)
  target_compile_options(meso-image-reader-test PRIVATE ${MESO_WARNINGS})
  target_compile_definitions(meso-image-reader-test PRIVATE GLM_FORCE_XYZW_ONLY
    MESO_VERSION="${PROJECT_VERSION}" MESO_READER_TEST_REQUESTS)
  target_link_libraries(meso-image-reader-test PRIVATE meso_io nlohmann_json::nlohmann_json
    fmt::fmt glm::glm)
  add_dependencies(meso-image-reader-test meso_oiio meso_assimp)
endif()
