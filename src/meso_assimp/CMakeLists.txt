# meso_assimp.so: the mesh formats meso reads through Assimp, loaded on first use
# (src/meso/io/mesh/assimp_backend.h), so that runs which touch only OBJ, PLY, STL and glTF files
# never load Assimp and the libraries it pulls in. It carries its own copy of the core files
# it uses.
add_library(meso_assimp MODULE
  assimp_mesh.cpp
  ${PROJECT_SOURCE_DIR}/src/meso/core/result.cpp
  ${PROJECT_SOURCE_DIR}/src/meso/core/check.cpp)
set_target_properties(meso_assimp PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY
  ${PROJECT_BINARY_DIR}/lib/meso CXX_VISIBILITY_PRESET hidden)
target_include_directories(meso_assimp PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(meso_assimp PRIVATE ${MESO_WARNINGS})
target_compile_definitions(meso_assimp PRIVATE GLM_FORCE_XYZW_ONLY MESO_VERSION="${PROJECT_VERSION}")
target_link_libraries(meso_assimp PRIVATE assimp::assimp fmt::fmt glm::glm)
