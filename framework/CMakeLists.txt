configure_file(include/taut/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/taut/version.hpp @ONLY)

file(GLOB_RECURSE TAUT_FRAMEWORK_SOURCES CONFIGURE_DEPENDS src/core/*.cpp src/plugin/*.cpp
     src/runtime/*.cpp src/io/*.cpp)
add_library(taut SHARED ${TAUT_FRAMEWORK_SOURCES})
add_library(taut::taut ALIAS taut)
target_include_directories(taut PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>)
# Public: what the headers need (Eigen for Vec2, spdlog for loggers, Boost.Config
# for the export macro). Private: what only the framework's sources use.
target_link_libraries(taut
  PUBLIC Eigen3::Eigen spdlog::spdlog Boost::headers
  PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} Threads::Threads)
target_compile_definitions(taut PRIVATE BOOST_DLL_USE_STD_FS)
target_compile_options(taut PRIVATE -Wall -Wextra)
set_target_properties(taut PROPERTIES OUTPUT_NAME taut VERSION ${PROJECT_VERSION} SOVERSION 0)

# Test support: the contract suites every plugin of a kind instantiates.
file(GLOB TAUT_TESTING_SOURCES CONFIGURE_DEPENDS src/testing/*.cpp)
if(TAUT_BUILD_TESTS AND TAUT_TESTING_SOURCES)
  find_package(GTest REQUIRED)
  add_library(taut_testing STATIC ${TAUT_TESTING_SOURCES})
  add_library(taut::testing ALIAS taut_testing)
  target_link_libraries(taut_testing PUBLIC taut GTest::gtest)
endif()
