# Test support (tests/support/): the environment every test binary reads, helpers shared by the
# unit tests beside the code and the end-to-end tests here. An object library, so that the
# environment's static initializer is linked into every test program.
add_library(meso_test_support OBJECT support/test_environment.cpp support/test_support.cpp)
target_compile_definitions(meso_test_support PRIVATE ${MESO_TEST_PATHS})
target_compile_options(meso_test_support PRIVATE ${MESO_WARNINGS})
target_include_directories(meso_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meso_test_support PUBLIC meso meso_support GTest::gtest)

# End-to-end tests: C++ tests of the `meso` command and of rendering on EGL (tests/*_test.cpp,
# one binary), and shell tests of the CLI (tests/cli/*.sh, one CTest each). Each is found by
# glob, so a new test is a new file.
file(GLOB MESO_E2E_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(MESO_E2E_SOURCES)
  add_executable(meso_e2e_tests ${MESO_E2E_SOURCES})
  target_compile_options(meso_e2e_tests PRIVATE ${MESO_WARNINGS})
  target_link_libraries(meso_e2e_tests PRIVATE meso meso_support meso_test_support GTest::gtest_main PkgConfig::EPOXY)
  add_dependencies(meso_e2e_tests meso_cli)
  gtest_discover_tests(meso_e2e_tests DISCOVERY_TIMEOUT 60)
endif()

file(GLOB MESO_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${MESO_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name} COMMAND bash ${script})
  set_tests_properties(cli.${name} PROPERTIES ENVIRONMENT
    "MESO_SOURCE_DIR=${PROJECT_SOURCE_DIR};MESO_BINARY_DIR=${PROJECT_BINARY_DIR};MESO_EXE=$<TARGET_FILE:meso_cli>")
endforeach()

# The Python module's tests (pytest, with a Dask LocalCluster on loopback), run by Debian's
# interpreter against the module in build/python. Not in sanitized builds: an instrumented
# module cannot load into an interpreter that was not started with the sanitizers' runtime.
if(MESO_PYTHON_BUILT AND NOT MESO_SANITIZE)
  add_test(NAME python.meso COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
    ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.meso PROPERTIES TIMEOUT 600 ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MESO_SOURCE_DIR=${PROJECT_SOURCE_DIR};MESO_EXE=$<TARGET_FILE:meso_cli>")
endif()
