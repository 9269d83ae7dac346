# The Python module (docs/PYTHON.md): the package sombra/, its Python code and the extension
# _sombra over the commands' library, laid out in build/python/ (PYTHONPATH=build/python) and
# installed into SOMBRA_PYTHON_INSTALL_DIR under the prefix.
#
# Debian's interpreter searches lib/python3.X/dist-packages under /usr and /usr/local, the default;
# under any other prefix, name that directory in PYTHONPATH.
get_filename_component(site_directory_name "${Python3_SITEARCH}" NAME)
if(NOT site_directory_name)
  set(site_directory_name site-packages)
endif()
set(SOMBRA_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${site_directory_name}"
    CACHE STRING "Where the package sombra/ is installed, relative to the prefix")

set(package ${CMAKE_BINARY_DIR}/python/sombra)

# The module is glue over the static libraries: no link-time optimization (pybind11 adds it unless
# this is defined).
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(sombra_python MODULE ${sources})
set_target_properties(sombra_python PROPERTIES OUTPUT_NAME _sombra LIBRARY_OUTPUT_DIRECTORY ${package})
target_link_libraries(sombra_python PRIVATE sombra_commands)
target_compile_definitions(sombra_python PRIVATE SOMBRA_VERSION="${PROJECT_VERSION}")
# sombra's own symbols stay inside the module.
target_link_options(sombra_python PRIVATE -Wl,--exclude-libs,ALL)

# The package's Python files, copied at every change; _paths.py says where share/sombra is from
# the package, once for the build tree and once for the installed one.
file(GLOB python_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sombra/*.py)
set(copied)
foreach(file ${python_files})
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${package}/${name} COMMAND ${CMAKE_COMMAND} -E copy ${file} ${package}/${name}
                     DEPENDS ${file})
  list(APPEND copied ${package}/${name})
endforeach()
add_custom_target(sombra_python_files ALL DEPENDS ${copied})
add_dependencies(sombra_python sombra_python_files sombra_data)

file(RELATIVE_PATH build_data ${package} ${CMAKE_BINARY_DIR}/share/sombra)
file(CONFIGURE OUTPUT ${package}/_paths.py CONTENT "DATA_DIRECTORY = \"${build_data}\"\n")
if(IS_ABSOLUTE "${SOMBRA_PYTHON_INSTALL_DIR}")
  file(RELATIVE_PATH installed_data ${SOMBRA_PYTHON_INSTALL_DIR}/sombra ${CMAKE_INSTALL_PREFIX}/share/sombra)
else()
  file(RELATIVE_PATH installed_data /prefix/${SOMBRA_PYTHON_INSTALL_DIR}/sombra /prefix/share/sombra)
endif()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/install/_paths.py CONTENT "DATA_DIRECTORY = \"${installed_data}\"\n")

install(TARGETS sombra_python LIBRARY DESTINATION ${SOMBRA_PYTHON_INSTALL_DIR}/sombra)
install(FILES ${python_files} ${CMAKE_CURRENT_BINARY_DIR}/install/_paths.py DESTINATION ${SOMBRA_PYTHON_INSTALL_DIR}/sombra)
