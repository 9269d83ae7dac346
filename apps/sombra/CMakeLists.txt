file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(sombra ${sources})
target_link_libraries(sombra PRIVATE sombra::core sombra::gpu CLI11::CLI11 nlohmann_json::nlohmann_json)
