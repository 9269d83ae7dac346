find_package(glfw3 REQUIRED)
find_package(Vulkan REQUIRED)
# Debian's libimgui-dev: one static library with the GLFW and Vulkan backends compiled in.
find_library(IMGUI_LIBRARY imgui REQUIRED)
find_path(IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui REQUIRED)

file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/view/*.cpp)
add_executable(sombra ${sources})
target_include_directories(sombra PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} SYSTEM PRIVATE ${IMGUI_INCLUDE_DIR}
                           ${IMGUI_INCLUDE_DIR}/backends)
target_link_libraries(sombra PRIVATE sombra::core sombra::gpu CLI11::CLI11 nlohmann_json::nlohmann_json
                      ${IMGUI_LIBRARY} glfw Vulkan::Vulkan)
