find_package(glfw3 REQUIRED)
find_package(Vulkan REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian's libimgui-dev: one static library with the GLFW and Vulkan backends compiled in, on stb.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_get_variable(IMGUI_INCLUDEDIR imgui includedir)

# The viewer (`sombra view`) as a library of its own, so that tests/view can test its parts.
file(GLOB view_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/view/*.cpp)
add_library(sombra_viewer STATIC ${view_sources})
target_include_directories(sombra_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/view
                           SYSTEM PRIVATE ${IMGUI_INCLUDEDIR}/backends)
target_link_libraries(sombra_viewer PUBLIC sombra::core sombra::gpu PRIVATE PkgConfig::IMGUI glfw Vulkan::Vulkan)

file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(sombra ${sources})
target_link_libraries(sombra PRIVATE sombra_viewer sombra::core sombra::gpu CLI11::CLI11 nlohmann_json::nlohmann_json)
