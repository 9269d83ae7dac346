# Each bench/*.cpp is one Google Benchmark program (build/bin/<name>).
get_filename_component(SOMBRA_SCENES_DIR ${CMAKE_SOURCE_DIR}/../shared/scenes ABSOLUTE)
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE sombra::core benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE SOMBRA_SCENES_DIR="${SOMBRA_SCENES_DIR}")
endforeach()
