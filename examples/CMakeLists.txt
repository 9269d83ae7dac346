# Two programs that use sombra as an installed package, as another project would:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<sombra's install prefix>
cmake_minimum_required(VERSION 3.25)
project(sombra_examples LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(sombra 0.1 CONFIG REQUIRED)

# CPU only: load, silhouette towards the light, exact shadow mask from the Embree reference.
add_executable(cpu_shadow_mask cpu_shadow_mask.cpp)
target_link_libraries(cpu_shadow_mask PRIVATE sombra::core)

# Headless Vulkan renderer: one method's mask.
add_executable(gpu_shadow_mask gpu_shadow_mask.cpp)
target_link_libraries(gpu_shadow_mask PRIVATE sombra::core sombra::gpu)
