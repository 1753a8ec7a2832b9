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

# The exact mode (exact_puller.hpp) on hand-built plans, and on PiBT-8 plans
# through the real modules.
taut_add_test(exact_pull_test
  SOURCES exact_pull_test.cpp ${TAUT_STRING_PULL_SOURCES}
  LIBRARIES taut_test_support)
target_include_directories(exact_pull_test PRIVATE ${PROJECT_SOURCE_DIR}/plugins/string_pull)
taut_add_test(exact_pull_plan_test SOURCES exact_pull_plan_test.cpp LIBRARIES taut_test_support)

# configs/exact_smooth.toml has no resolver: its plans, checked by the
# independent Python checker, must be collision-free as they come.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(_exact_out ${CMAKE_CURRENT_BINARY_DIR}/exact_smooth_warehouse.json)
  add_test(NAME IndependentCheck.exact_smooth
           COMMAND sh -c "'${PROJECT_BINARY_DIR}/bin/taut' plan --config configs/exact_smooth.toml --map maps/warehouse-20-40-10-2-1.map --scen maps/warehouse-20-40-10-2-1-random-3.scen --agents 150 --radius 0.45 -q --out '${_exact_out}' && '${Python3_EXECUTABLE}' tests/tools/check_plan.py '${_exact_out}' maps/warehouse-20-40-10-2-1.map --require-goals"
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(IndependentCheck.exact_smooth PROPERTIES TIMEOUT 600)
  # The same with the refined grid plan (LaCAM, the refiner, straight candidates).
  set(_refined_out ${CMAKE_CURRENT_BINARY_DIR}/exact_smooth_refined_warehouse.json)
  add_test(NAME IndependentCheck.exact_smooth_refined
           COMMAND sh -c "'${PROJECT_BINARY_DIR}/bin/taut' plan --config configs/exact_smooth_refined.toml --map maps/warehouse-20-40-10-2-1.map --scen maps/warehouse-20-40-10-2-1-random-3.scen --agents 100 -q --out '${_refined_out}' && '${Python3_EXECUTABLE}' tests/tools/check_plan.py '${_refined_out}' maps/warehouse-20-40-10-2-1.map --require-goals"
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(IndependentCheck.exact_smooth_refined PROPERTIES TIMEOUT 600)
endif()
