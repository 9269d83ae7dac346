find_package(glfw3 REQUIRED)
find_package(Vulkan REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian's libimgui-dev: one static library with the GLFW and Vulkan backends compiled in, on stb.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/view/*.cpp)
add_executable(sombra ${sources})
target_include_directories(sombra SYSTEM PRIVATE ${IMGUI_INCLUDE_DIRS} /usr/include/imgui/backends)
target_link_libraries(sombra PRIVATE sombra::core sombra::gpu CLI11::CLI11 nlohmann_json::nlohmann_json
                      PkgConfig::IMGUI glfw Vulkan::Vulkan)
