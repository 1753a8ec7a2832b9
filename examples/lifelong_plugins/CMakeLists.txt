# A task source and an assigner written outside taut, built against the
# installed package only:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<taut prefix> && cmake --build build
#   ctest --test-dir build          # their contract suites
cmake_minimum_required(VERSION 3.22)
project(lifelong_plugins LANGUAGES CXX)

find_package(taut 0.1 REQUIRED)

# build/taut_every_source.so and build/taut_nearest.so.
taut_add_plugin(every_source SOURCES every_source.cpp)
taut_add_plugin(nearest SOURCES nearest_assigner.cpp)
target_compile_options(taut_plugin_every_source PRIVATE -Wall -Wextra)
target_compile_options(taut_plugin_nearest PRIVATE -Wall -Wextra)

# The contract suites, one line each (contract_test.cpp), on the modules above.
enable_testing()
find_package(GTest REQUIRED)
add_executable(lifelong_contract_test contract_test.cpp)
target_link_libraries(lifelong_contract_test PRIVATE taut::testing GTest::gtest_main)
target_compile_definitions(lifelong_contract_test PRIVATE TAUT_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}"
                           TAUT_EXAMPLE_MAP="${TAUT_DATA_DIR}/maps/warehouse-20-40-10-2-1.map")
add_dependencies(lifelong_contract_test taut_plugin_every_source taut_plugin_nearest)
include(GoogleTest)
gtest_discover_tests(lifelong_contract_test)
