# meso_support: code that only benchmarks, tests and docs use (bench drivers and their tables,
# test height maps and scenes, CPU reference shading), kept out of libmeso. Its unit tests
# (*_test.cpp) join meso_unit_tests.
file(GLOB_RECURSE MESO_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER MESO_SUPPORT_SOURCES EXCLUDE REGEX "_test\\.cpp$")
add_library(meso_support STATIC ${MESO_SUPPORT_SOURCES})
target_include_directories(meso_support PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_options(meso_support PRIVATE ${MESO_WARNINGS})
target_link_libraries(meso_support PUBLIC meso PRIVATE PkgConfig::EPOXY)

if(MESO_BUILD_TESTS)
  file(GLOB_RECURSE MESO_SUPPORT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  target_sources(meso_unit_tests PRIVATE ${MESO_SUPPORT_TEST_SOURCES})
  target_link_libraries(meso_unit_tests PRIVATE meso_support)
endif()
