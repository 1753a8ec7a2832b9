configure_file(include/taut/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/taut/version.hpp @ONLY)

file(GLOB_RECURSE TAUT_FRAMEWORK_SOURCES CONFIGURE_DEPENDS src/core/*.cpp src/plugin/*.cpp
     src/runtime/*.cpp src/io/*.cpp)
find_package(PNG REQUIRED)
add_library(taut SHARED ${TAUT_FRAMEWORK_SOURCES})
add_library(taut::taut ALIAS taut)
target_include_directories(taut PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The public headers need C++20: a consumer of taut::taut gets it as a compile
# feature, not by guessing.
target_compile_features(taut PUBLIC cxx_std_20)
# Public: what the headers need (Eigen for Vec2, spdlog for loggers, Boost.Config
# for the export macro). Private: what only the framework's sources use.
target_link_libraries(taut
  PUBLIC Eigen3::Eigen spdlog::spdlog Boost::headers
  PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} Threads::Threads
          PNG::PNG)  # ROS maps' PNG images (libpng-dev, which libcairo2-dev depends on)
# The registry's default plugin folder, relative to the running executable.
target_compile_definitions(taut PRIVATE BOOST_DLL_USE_STD_FS
  TAUT_PLUGIN_RELATIVE_DIR="${TAUT_PLUGIN_RELATIVE_DIR}")
target_compile_options(taut PRIVATE -Wall -Wextra)
set_target_properties(taut PROPERTIES OUTPUT_NAME taut VERSION ${PROJECT_VERSION} SOVERSION 0
                                      EXPORT_NAME taut)

# taut::testing: the contract suites a plugin of each kind instantiates with
# one macro (taut/testing/*.hpp). Built and installed whenever GoogleTest is
# available, so third parties can run them on their plugins.
file(GLOB TAUT_TESTING_SOURCES CONFIGURE_DEPENDS src/testing/*.cpp)
if(NOT TARGET GTest::gtest)
  find_package(GTest QUIET)
endif()
if(TARGET GTest::gtest AND TAUT_TESTING_SOURCES)
  add_library(taut_testing STATIC ${TAUT_TESTING_SOURCES})
  add_library(taut::testing ALIAS taut_testing)
  target_link_libraries(taut_testing PUBLIC taut GTest::gtest)
  target_compile_options(taut_testing PRIVATE -Wall -Wextra)
  set_target_properties(taut_testing PROPERTIES EXPORT_NAME testing POSITION_INDEPENDENT_CODE ON)
endif()
