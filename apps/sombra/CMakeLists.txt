find_package(glfw3 REQUIRED)
find_package(Vulkan REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian's libimgui-dev: one static library with the GLFW and Vulkan backends compiled in, on stb.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_get_variable(IMGUI_INCLUDEDIR imgui includedir)

# What the CLI and the viewer render through: one ShadowBackend per method (a Vulkan session, or
# the Embree reference for rt-cpu).
file(GLOB backend_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/backend/*.cpp)
add_library(sombra_backend STATIC ${backend_sources})
target_include_directories(sombra_backend PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/backend)
target_link_libraries(sombra_backend PUBLIC sombra::core sombra::gpu)

# The viewer (`sombra view`) as a library of its own, so that tests/view can test its parts.
file(GLOB view_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/view/*.cpp)
add_library(sombra_viewer STATIC ${view_sources})
target_include_directories(sombra_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/view
                           SYSTEM PRIVATE ${IMGUI_INCLUDEDIR}/backends)
target_link_libraries(sombra_viewer PUBLIC sombra::core sombra::gpu sombra_backend
                      PRIVATE PkgConfig::IMGUI glfw Vulkan::Vulkan)

# The commands as a library, every source but main.cpp and the viewer's command: the sombra
# executable and the Python module (python/) run the same code.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM command_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/view_command.cpp)
add_library(sombra_commands STATIC ${command_sources})
target_include_directories(sombra_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sombra_commands PUBLIC sombra_backend sombra::core sombra::gpu CLI11::CLI11
                      nlohmann_json::nlohmann_json)

add_executable(sombra main.cpp view_command.cpp)
target_link_libraries(sombra PRIVATE sombra_commands sombra_viewer)

# Suites name real scenes as ${SOMBRA_SCENES}/...; unset, that is the repository's ../shared/scenes.
get_filename_component(SOMBRA_DEFAULT_SCENES ${CMAKE_SOURCE_DIR}/../shared/scenes ABSOLUTE)
target_compile_definitions(sombra_commands PRIVATE SOMBRA_DEFAULT_SCENES="${SOMBRA_DEFAULT_SCENES}")

# The commit the binary was built from, for every benchmark row: refreshed at each build,
# rewritten only when it changed.
set(commit_header ${CMAKE_CURRENT_BINARY_DIR}/generated/sombra_commit.hpp)
add_custom_target(sombra_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_SOURCE_DIR} -DOUTPUT=${commit_header} -P ${CMAKE_CURRENT_SOURCE_DIR}/commit.cmake
  BYPRODUCTS ${commit_header})
target_include_directories(sombra_commands PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_dependencies(sombra_commands sombra_commit)

# Built-in suites and the report generator in share/sombra beside bin/, as cmake --install lays
# them out, so the executable finds them the same way in both (data_directory.hpp).
add_custom_target(sombra_data ALL
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_SOURCE_DIR}/bench/suites ${CMAKE_BINARY_DIR}/share/sombra/suites
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_SOURCE_DIR}/scripts/report.py ${CMAKE_BINARY_DIR}/share/sombra/report.py)
add_dependencies(sombra sombra_data)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/bench/suites DESTINATION share/sombra)
install(PROGRAMS ${CMAKE_SOURCE_DIR}/scripts/report.py DESTINATION share/sombra)
