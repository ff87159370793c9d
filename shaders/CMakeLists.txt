# Shaders live as files under shaders/ and are embedded into the binary at build time, so
# `meso` runs from any directory. embed_shaders.cmake writes one C++ table of (name, text).
file(GLOB_RECURSE MESO_SHADER_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl ${CMAKE_CURRENT_SOURCE_DIR}/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/*.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/*.geom ${CMAKE_CURRENT_SOURCE_DIR}/*.tesc ${CMAKE_CURRENT_SOURCE_DIR}/*.tese
  ${CMAKE_CURRENT_SOURCE_DIR}/*.comp ${CMAKE_CURRENT_SOURCE_DIR}/*.arbvp ${CMAKE_CURRENT_SOURCE_DIR}/*.arbfp)
set(MESO_SHADER_FILES ${MESO_SHADER_FILES} PARENT_SCOPE)
set(EMBEDDED ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
list(TRANSFORM MESO_SHADER_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE SHADER_PATHS)
# The list itself is a dependency (rewritten only when it changes), so that a removed shader
# leaves the table too.
string(JOIN "\n" MESO_SHADER_LIST ${MESO_SHADER_FILES})
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/shader_list.txt CONTENT "${MESO_SHADER_LIST}\n")
add_custom_command(
  OUTPUT ${EMBEDDED}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DOUTPUT=${EMBEDDED}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${SHADER_PATHS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
          ${CMAKE_CURRENT_BINARY_DIR}/shader_list.txt
  COMMENT "Embedding shaders")
add_library(meso_shaders STATIC ${EMBEDDED})
