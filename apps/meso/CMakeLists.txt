# The `meso` command: main.cpp holds the table of subcommands, one file per subcommand.
file(GLOB MESO_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(meso_cli ${MESO_APP_SOURCES})
set_target_properties(meso_cli PROPERTIES OUTPUT_NAME meso RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_compile_options(meso_cli PRIVATE ${MESO_WARNINGS})
# The viewer (view.cpp) opens a GLFW window with a Dear ImGui panel.
target_link_libraries(meso_cli PRIVATE meso meso_support CLI11::CLI11 glfw PkgConfig::EPOXY PkgConfig::IMGUI)
target_include_directories(meso_cli SYSTEM PRIVATE /usr/include/imgui/backends)
