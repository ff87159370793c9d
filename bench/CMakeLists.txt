# One benchmark program per file: bench/<name>.cpp becomes bench_<name>. Each prints one
# aligned line per case with its ratio to the baseline measured in the same run; the figures
# and their commands are in docs/PERFORMANCE.md.
find_package(benchmark REQUIRED)
file(GLOB MESO_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${MESO_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(bench_${name} ${source})
  set_target_properties(bench_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  target_compile_options(bench_${name} PRIVATE ${MESO_WARNINGS})
  target_link_libraries(bench_${name} PRIVATE meso meso_support benchmark::benchmark PkgConfig::EPOXY)
  target_compile_definitions(bench_${name} PRIVATE MESO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
