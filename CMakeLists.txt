cmake_minimum_required(VERSION 3.22)
project(taut VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TAUT_BUILD_TESTS "Build the test suite" ON)
option(TAUT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

# One layout for the build tree and the install tree (GNUInstallDirs): bin/taut
# finds its plugins in <libdir>/taut/plugins and its configs and maps in
# <datadir>/taut, both relative to itself, so the build tree runs as it is and
# an install works wherever its prefix is.
include(GNUInstallDirs)
set(TAUT_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/taut/plugins)
set(TAUT_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/taut)
set(TAUT_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/taut)
file(RELATIVE_PATH TAUT_PLUGIN_RELATIVE_DIR /${CMAKE_INSTALL_BINDIR} /${TAUT_PLUGIN_INSTALL_DIR})
file(RELATIVE_PATH TAUT_DATA_RELATIVE_DIR /${CMAKE_INSTALL_BINDIR} /${TAUT_DATA_INSTALL_DIR})
file(RELATIVE_PATH TAUT_LIB_RELATIVE_DIR /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_LIBDIR})
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(TAUT_PLUGIN_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${TAUT_PLUGIN_INSTALL_DIR})
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)

find_package(Boost 1.74 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(spdlog REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

include(cmake/TautPlugin.cmake)
include(cmake/TautSanitize.cmake)

add_subdirectory(framework)
add_subdirectory(plugins)
add_subdirectory(apps)
include(cmake/TautInstall.cmake)

if(TAUT_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
endif()
if(TAUT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(TAUT_BUILD_BENCHMARKS AND TARGET benchmark::benchmark)
  add_subdirectory(bench)
endif()
