# The Python module `taut` (pybind11): built by default when pybind11 and the
# Python 3 headers are found. The build tree's package is
# <build>/python/taut (put <build>/python on PYTHONPATH); `cmake --install`
# puts it in TAUT_PYTHON_INSTALL_DIR/taut.
# Not in sanitizer builds: an uninstrumented python3 cannot load an
# instrumented module (and LeakSanitizer would report the interpreter's own
# allocations).
if(TAUT_SANITIZE)
  message(STATUS "taut Python module: not built with TAUT_SANITIZE")
  return()
endif()

# Debian's interpreter when there is one: the one python3-numpy and
# python3-pytest serve (a python3 earlier on PATH may lack them).
if(EXISTS /usr/bin/python3 AND NOT DEFINED CACHE{Python3_EXECUTABLE})
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the taut module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "taut Python module: not built (needs pybind11-dev and python3-dev)")
  return()
endif()

set(TAUT_PYTHON_INSTALL_DIR
    lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
    CACHE STRING "where cmake --install puts the Python package taut (relative to the prefix)")
set(TAUT_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/python/taut)

file(GLOB TAUT_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# to_plan_file.cpp: the plan file taut plan writes, for Plan.save.
pybind11_add_module(taut_python MODULE ${TAUT_PYTHON_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/../to_plan_file.cpp)
target_link_libraries(taut_python PRIVATE taut taut_render)  # taut_render: the SVG pictures
target_compile_options(taut_python PRIVATE -Wall -Wextra)
# libtaut relative to the module, in the build tree and in an install.
file(RELATIVE_PATH _build_lib ${TAUT_PYTHON_BUILD_DIR} ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
file(RELATIVE_PATH _install_lib /${TAUT_PYTHON_INSTALL_DIR}/taut /${CMAKE_INSTALL_LIBDIR})
set_target_properties(taut_python PROPERTIES OUTPUT_NAME _taut LIBRARY_OUTPUT_DIRECTORY ${TAUT_PYTHON_BUILD_DIR}
                                             BUILD_RPATH "\$ORIGIN/${_build_lib}"
                                             INSTALL_RPATH "\$ORIGIN/${_install_lib}")
add_dependencies(taut_python taut_all_plugins)
# taut.testing.resolver_contract: the contract suites, when GoogleTest is there.
if(TARGET taut_testing)
  target_link_libraries(taut_python PRIVATE taut_testing)
  target_compile_definitions(taut_python PRIVATE TAUT_PYTHON_CONTRACTS)
else()
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/contract_binding.cpp PROPERTIES HEADER_FILE_ONLY ON)
endif()

# The package's Python files, and _paths.py: where bin/ is relative to the
# package (the plugins and the bundled configs are found from there, as
# bin/taut finds them).
file(RELATIVE_PATH _build_bin ${TAUT_PYTHON_BUILD_DIR} ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
file(RELATIVE_PATH _install_bin /${TAUT_PYTHON_INSTALL_DIR}/taut /${CMAKE_INSTALL_BINDIR})
set(_paths "PLUGIN_DIR = \"@BIN@/${TAUT_PLUGIN_RELATIVE_DIR}\"\nDATA_DIR = \"@BIN@/${TAUT_DATA_RELATIVE_DIR}\"\n")
string(REPLACE "@BIN@" "${_build_bin}" _build_paths "${_paths}")
string(REPLACE "@BIN@" "${_install_bin}" _install_paths "${_paths}")
file(GENERATE OUTPUT ${TAUT_PYTHON_BUILD_DIR}/_paths.py CONTENT "${_build_paths}")
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/install/_paths.py CONTENT "${_install_paths}")
file(GLOB TAUT_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/taut/*.py)
foreach(f IN LISTS TAUT_PYTHON_FILES)
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${TAUT_PYTHON_BUILD_DIR}/${name} COPYONLY)
endforeach()

install(TARGETS taut_python LIBRARY DESTINATION ${TAUT_PYTHON_INSTALL_DIR}/taut)
install(FILES ${TAUT_PYTHON_FILES} ${CMAKE_CURRENT_BINARY_DIR}/install/_paths.py
        DESTINATION ${TAUT_PYTHON_INSTALL_DIR}/taut)
