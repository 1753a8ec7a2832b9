# Internals: the plugin's sources compiled into the test.
taut_add_test(string_pull_test
  SOURCES string_pull_test.cpp critical_regions_test.cpp interaction_index_test.cpp
          ${TAUT_STRING_PULL_SOURCES}
  LIBRARIES taut_test_support)
target_include_directories(string_pull_test PRIVATE ${PROJECT_SOURCE_DIR}/plugins/string_pull)

# The real module, loaded through the registry.
taut_add_test(string_pull_plugin_test SOURCES string_pull_plugin_test.cpp LIBRARIES taut_test_support)

# Quality and speed on real PiBT-8 plans (needs taut_pibt8.so at run time):
# build/bench/string_pull_bench. Not part of the test suite.
if(TARGET benchmark::benchmark)
  add_executable(string_pull_bench string_pull_bench.cpp)
  target_link_libraries(string_pull_bench PRIVATE taut benchmark::benchmark)
  target_compile_definitions(string_pull_bench PRIVATE TAUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                       TAUT_PLUGIN_DIR="${TAUT_PLUGIN_OUTPUT_DIRECTORY}")
  set_target_properties(string_pull_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
  add_dependencies(string_pull_bench taut_all_plugins)
endif()
