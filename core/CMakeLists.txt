# One static library per module so that a module builds and tests without the ones above it:
# util <- scene <- topology <- silhouette <- shadow_volume; reference (on topology, for facing())
# and image beside them.
# Each module exports only its own headers (include/sombra/<module>/, reached through a link in
# the build tree), so a header of a module it does not depend on does not compile.
function(sombra_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/*.cpp)
  if(sources)
    add_library(sombra_${name} STATIC ${sources})
    set(scope PUBLIC)
  else()
    add_library(sombra_${name} INTERFACE)
    set(scope INTERFACE)
  endif()
  add_library(sombra::${name} ALIAS sombra_${name})
  set(include_root ${CMAKE_CURRENT_BINARY_DIR}/include/${name})
  file(MAKE_DIRECTORY ${include_root}/sombra)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/include/sombra/${name} ${include_root}/sombra/${name} SYMBOLIC)
  target_include_directories(sombra_${name} ${scope} $<BUILD_INTERFACE:${include_root}>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(sombra_${name} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS sombra_${name} EXPORT sombraTargets)
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/sombra/${name} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sombra)
  # Highway's per-target re-inclusion names a module's source file from src/.
  if(sources)
    target_include_directories(sombra_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  endif()
  target_link_libraries(sombra_${name} ${scope} ${M_DEPS})
endfunction()

sombra_module(util DEPS glm::glm fmt::fmt spdlog::spdlog Threads::Threads)
sombra_module(image DEPS sombra::util TBB::tbb hwy::hwy)
sombra_module(scene DEPS sombra::util assimp::assimp)
sombra_module(topology DEPS sombra::scene TBB::tbb)
# closed_parts.cpp's exact predicates; private, so that -frounding-math stays out of the modules above.
target_link_libraries(sombra_topology PRIVATE CGAL::CGAL)
sombra_module(silhouette DEPS sombra::topology hwy::hwy TBB::tbb OpenCL::OpenCL)
# The OpenCL kernel's source, embedded at build time as sombra::kernels::kReferenceEdgeClSource.
set(opencl_source ${CMAKE_CURRENT_SOURCE_DIR}/src/silhouette/reference_edge.cl)
set(opencl_embedded ${CMAKE_CURRENT_BINARY_DIR}/reference_edge_cl.cpp)
add_custom_command(
  OUTPUT ${opencl_embedded}
  COMMAND ${CMAKE_COMMAND} -DCL=${opencl_source} -DCPP=${opencl_embedded}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_opencl.cmake
  DEPENDS ${opencl_source} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_opencl.cmake
  COMMENT "embed reference_edge.cl")
target_sources(sombra_silhouette PRIVATE ${opencl_embedded})
target_compile_definitions(sombra_silhouette PRIVATE CL_TARGET_OPENCL_VERSION=120)
sombra_module(shadow_volume DEPS sombra::silhouette)
sombra_module(octree DEPS sombra::silhouette TBB::tbb)
sombra_module(reference DEPS sombra::scene sombra::topology sombra::image embree TBB::tbb CGAL::CGAL hwy::hwy)

add_library(sombra_core INTERFACE)
add_library(sombra::core ALIAS sombra_core)
target_link_libraries(sombra_core INTERFACE sombra::util sombra::image sombra::scene sombra::topology
  sombra::silhouette sombra::shadow_volume sombra::octree sombra::reference)
set_target_properties(sombra_core PROPERTIES EXPORT_NAME core)
install(TARGETS sombra_core EXPORT sombraTargets)
