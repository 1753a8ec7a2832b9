# An out-of-tree taut plugin, built against the installed package only:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<taut prefix> && cmake --build build
#   ctest --test-dir build          # the resolver contract suite on this plugin
cmake_minimum_required(VERSION 3.22)
project(delay_resolver LANGUAGES CXX)

find_package(taut 0.1 REQUIRED)

# build/taut_delay_resolver.so, with the flags every taut plugin needs.
taut_add_plugin(delay_resolver SOURCES delay_resolver.cpp)
target_compile_options(taut_plugin_delay_resolver PRIVATE -Wall -Wextra)

# The contract suite, in one line (contract_test.cpp), loading the module above.
enable_testing()
find_package(GTest REQUIRED)
add_executable(delay_resolver_contract_test contract_test.cpp)
target_link_libraries(delay_resolver_contract_test PRIVATE taut::testing GTest::gtest_main)
target_compile_definitions(delay_resolver_contract_test PRIVATE TAUT_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(delay_resolver_contract_test taut_plugin_delay_resolver)
include(GoogleTest)
gtest_discover_tests(delay_resolver_contract_test)
