# `cmake --install build [--prefix DIR]`: the meso command and its helper programs, the module
# libraries, the public headers, and a CMake package, so that another project takes meso with
#   find_package(meso REQUIRED)
#   target_link_libraries(app PRIVATE meso::meso)
# (examples/ is such a project; tests/cli/installed_package.sh builds it against an install).

# The headers installed: include/meso/*.h (the public API, one per module and meso.h) and every
# header of meso's they reach through #include <meso/...>, which users need to compile but do
# not include themselves. The rest of src/meso/ stays private.
function(meso_header_closure out)
  set(todo ${ARGN})
  set(seen "")
  while(todo)
    list(POP_FRONT todo header)
    if(header IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${header})
    if(EXISTS ${PROJECT_SOURCE_DIR}/include/${header})
      set(path ${PROJECT_SOURCE_DIR}/include/${header})
    elseif(EXISTS ${PROJECT_SOURCE_DIR}/src/${header})
      set(path ${PROJECT_SOURCE_DIR}/src/${header})
    else()
      message(FATAL_ERROR "meso header <${header}> is included but does not exist")
    endif()
    # An edit to a header's includes changes the list: configure again then.
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${path})
    file(STRINGS ${path} includes REGEX "^#include <meso/[^>]+>")
    foreach(line ${includes})
      string(REGEX REPLACE "^#include <(meso/[^>]+)>.*" "\\1" included "${line}")
      list(APPEND todo ${included})
    endforeach()
  endwhile()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()

file(GLOB _public RELATIVE ${PROJECT_SOURCE_DIR}/include CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/include/meso/*.h)
meso_header_closure(MESO_INSTALLED_HEADERS ${_public})
list(SORT MESO_INSTALLED_HEADERS)
# The list as the include check reads it (tools/check_public_headers.sh).
string(REPLACE ";" "\n" _list "${MESO_INSTALLED_HEADERS}")
file(WRITE ${PROJECT_BINARY_DIR}/installed_headers.txt "${_list}\n")
foreach(header ${MESO_INSTALLED_HEADERS})
  if(EXISTS ${PROJECT_SOURCE_DIR}/include/${header})
    set(path ${PROJECT_SOURCE_DIR}/include/${header})
  else()
    set(path ${PROJECT_SOURCE_DIR}/src/${header})
  endif()
  get_filename_component(dir ${header} DIRECTORY)
  install(FILES ${path} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${dir})
endforeach()

list(TRANSFORM MESO_MODULES PREPEND meso_ OUTPUT_VARIABLE _module_targets)
install(TARGETS ${_module_targets} meso meso_shaders EXPORT mesoTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT mesoTargets NAMESPACE meso:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/meso)
include(CMakePackageConfigHelpers)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/mesoConfig.cmake.in
  ${PROJECT_BINARY_DIR}/mesoConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/meso)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mesoConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/mesoConfig.cmake ${PROJECT_BINARY_DIR}/mesoConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/meso)

# The command line, and the programs and modules it starts or loads on demand, which it looks
# for in ../lib/meso/ beside its own folder (io/isolation/module_loader.h).
install(TARGETS meso_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS meso-image-reader RUNTIME DESTINATION lib/meso)
install(TARGETS meso_oiio meso_assimp LIBRARY DESTINATION lib/meso)
