include(GoogleTest)

# Each tests/<module>/*.cpp is one test program linked against that module.
# SOMBRA_SCENES_DIR points at ../shared/scenes; tests that need the real scenes skip only when absent.
# SOMBRA_REGRESSIONS_DIR holds every input that ever crashed or hung an importer (scene/regressions).
get_filename_component(SOMBRA_SCENES_DIR ${CMAKE_SOURCE_DIR}/../shared/scenes ABSOLUTE)

function(sombra_tests module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  foreach(src ${sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${name} PRIVATE SOMBRA_SCENES_DIR="${SOMBRA_SCENES_DIR}"
      SOMBRA_REGRESSIONS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scene/regressions")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${module})
    set_property(GLOBAL APPEND PROPERTY sombra_tests_of_${module} ${name})
  endforeach()
endfunction()

sombra_tests(util sombra::util)
sombra_tests(image sombra::image)
sombra_tests(scene sombra::scene)
sombra_tests(topology sombra::topology)
sombra_tests(silhouette sombra::silhouette)
sombra_tests(shadow_volume sombra::shadow_volume sombra::reference)
sombra_tests(reference sombra::reference sombra::topology)
sombra_tests(octree sombra::octree)
# The core modules' test programs alone, which scripts/test builds and runs again under the
# sanitizers (without the GPU tests, the CLI and the benchmarks).
set(core_test_programs)
foreach(module util image scene topology silhouette shadow_volume octree reference)
  get_property(programs GLOBAL PROPERTY sombra_tests_of_${module})
  list(APPEND core_test_programs ${programs})
endforeach()
add_custom_target(sombra_core_tests DEPENDS ${core_test_programs})
sombra_tests(gpu sombra::gpu sombra::reference sombra::octree sombra::shadow_volume)
# The referee's filters (core/src/reference), tested directly.
target_include_directories(filtered_predicates_test PRIVATE ${CMAKE_SOURCE_DIR}/core/src/reference)
# The referee's candidate search, tested directly.
target_include_directories(crossing_candidates_test PRIVATE ${CMAKE_SOURCE_DIR}/core/src/reference)
# The tile tracer's kernels, tested directly.
target_include_directories(tile_kernels_test PRIVATE ${CMAKE_SOURCE_DIR}/core/src/reference)
# The renderer's test-only hooks (gpu/src/renderer_hooks.hpp), for the tests that set them.
target_include_directories(gpu_redecision_test PRIVATE ${CMAKE_SOURCE_DIR}/gpu/src)
target_include_directories(gpu_record_test PRIVATE ${CMAKE_SOURCE_DIR}/gpu/src)
# The HSSV octree's GPU layout (gpu/src/methods/hssv/hssv_octree_buffers.hpp: how its IDs are cut in pieces).
target_include_directories(gpu_hssv_test PRIVATE ${CMAKE_SOURCE_DIR}/gpu/src)
# The GPU's exact determinant sign (gpu/src/glsl/exact_orientation.glslh) through a probe shader of
# the test's own, on the library's context and compute stages.
set(SOMBRA_SHADER_DIR ${CMAKE_CURRENT_BINARY_DIR}/shaders)
set(probe_shaders)
sombra_embed_shader(probe_shaders ${CMAKE_CURRENT_SOURCE_DIR}/gpu/exact_orientation_probe.comp.glsl
                    exact_orientation_probe_comp comp)
target_sources(gpu_exact_orientation_test PRIVATE ${probe_shaders})
target_include_directories(gpu_exact_orientation_test PRIVATE ${CMAKE_SOURCE_DIR}/gpu/src)
# White-box: the context's shared compute pipelines, through a probe shader of its own and the
# exact sign's.
set(shared_pipeline_shaders)
sombra_embed_shader(shared_pipeline_shaders ${CMAKE_CURRENT_SOURCE_DIR}/gpu/shared_pipeline_probe.comp.glsl
                    shared_pipeline_probe_comp comp)
target_sources(gpu_shared_pipelines_test PRIVATE ${shared_pipeline_shaders} ${probe_shaders})
target_include_directories(gpu_shared_pipelines_test PRIVATE ${CMAKE_SOURCE_DIR}/gpu/src)
# White-box: the context's memory pool itself (gpu/src).
target_include_directories(gpu_memory_pool_test PRIVATE ${CMAKE_SOURCE_DIR}/gpu/src)
sombra_tests(view sombra_viewer)
# The option matrix compares against digests recorded beside it.
target_compile_definitions(gpu_option_matrix_test PRIVATE SOMBRA_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:sombra> ${SOMBRA_SCENES_DIR})
# Exit 77: every check passed but a scene of ../shared/scenes was absent (listed as skipped).
set_tests_properties(cli PROPERTIES LABELS cli TIMEOUT 600 SKIP_RETURN_CODE 77)
add_test(NAME cli_docs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/docs_test.sh $<TARGET_FILE:sombra>
         ${CMAKE_SOURCE_DIR}/docs/CLI.md)
set_tests_properties(cli_docs PROPERTIES LABELS cli TIMEOUT 120)
add_test(NAME view COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/view_test.sh $<TARGET_FILE:sombra>)
set_tests_properties(view PROPERTIES LABELS cli TIMEOUT 300 SKIP_RETURN_CODE 77)

add_test(NAME report COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/report_test.sh $<TARGET_FILE:sombra> ${SOMBRA_SCENES_DIR})
set_tests_properties(report PROPERTIES LABELS cli TIMEOUT 300 SKIP_RETURN_CODE 77)

add_test(NAME package COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/package_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
set_tests_properties(package PROPERTIES LABELS package TIMEOUT 600)

# The Python module's tests (pytest), one ctest test per file of tests/python/, run by the
# interpreter the module is built for with PYTHONPATH at build/python.
if(SOMBRA_BUILD_PYTHON)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(file ${python_tests})
    get_filename_component(name ${file} NAME_WE)
    string(REGEX REPLACE "^test_" "python_" name ${name})
    add_test(NAME ${name} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file})
    set_tests_properties(${name} PROPERTIES LABELS python TIMEOUT 600 ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;SOMBRA_CLI=$<TARGET_FILE:sombra>;SOMBRA_SCENES_DIR=${SOMBRA_SCENES_DIR};SOMBRA_BUILD_DIR=${CMAKE_BINARY_DIR};SOMBRA_SOURCE_DIR=${CMAKE_SOURCE_DIR};SOMBRA_PYTHON_INSTALL_DIR=${SOMBRA_PYTHON_INSTALL_DIR}")
  endforeach()
endif()
