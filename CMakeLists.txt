cmake_minimum_required(VERSION 3.25)
project(sombra VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(SOMBRA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SOMBRA_BUILD_BENCH "Build Google Benchmark programs" ON)
option(SOMBRA_PYTHON "Build the Python module (python/) where Python 3 with its headers, NumPy and pybind11 are found" ON)

# Silhouette kernels must produce bit-identical plane tests on every code path (scalar, SIMD,
# threads); contraction into FMA would make the scalar and vector paths round differently.
add_compile_options(-Wall -Wextra -ffp-contract=off)
if(SOMBRA_SANITIZE)
  # GCC 12 with the sanitizers reports maybe-uninitialized inside CGAL's Epic_converter (a
  # std::pair of a default Ray_3), which the same code without them does not: the Release build
  # keeps the warning.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                      -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(glm REQUIRED)
find_package(TBB REQUIRED)
find_package(hwy REQUIRED)
find_package(embree 3 REQUIRED)
# Header-only (5.5), with GMP and MPFR: the exact referee's filtered predicates.
find_package(CGAL REQUIRED)
find_package(assimp REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenCL REQUIRED)
find_package(GTest REQUIRED)
if(SOMBRA_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
set(SOMBRA_BUILD_PYTHON OFF)
if(SOMBRA_PYTHON)
  # Debian's interpreter, for which scripts/setup installs python3-dev, python3-numpy and
  # pybind11-dev (another python3 may come first on PATH); -DPython3_EXECUTABLE=... names another.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the module is built for")
  endif()
  find_package(Python3 3.9 COMPONENTS Interpreter Development.Module NumPy)
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(SOMBRA_BUILD_PYTHON ON)
    # The module is a shared object holding the static libraries: they are position independent.
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  else()
    message(STATUS "sombra: no Python module (needs Python 3 with headers, NumPy and pybind11; scripts/setup installs them)")
  endif()
endif()

enable_testing()
include(GNUInstallDirs)

add_subdirectory(core)
add_subdirectory(gpu)
add_subdirectory(apps/sombra)
install(TARGETS sombra)

# The package: find_package(sombra CONFIG) gives sombra::core (no GPU) and sombra::gpu.
include(CMakePackageConfigHelpers)
set(SOMBRA_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/sombra)
install(EXPORT sombraTargets NAMESPACE sombra:: DESTINATION ${SOMBRA_CMAKE_DIR})
configure_package_config_file(cmake/sombraConfig.cmake.in ${CMAKE_BINARY_DIR}/sombraConfig.cmake
                              INSTALL_DESTINATION ${SOMBRA_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/sombraConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/sombraConfig.cmake ${CMAKE_BINARY_DIR}/sombraConfigVersion.cmake
        DESTINATION ${SOMBRA_CMAKE_DIR})
if(SOMBRA_BUILD_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(tests)
if(SOMBRA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
