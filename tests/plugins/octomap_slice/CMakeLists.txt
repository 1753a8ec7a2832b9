# octomap_slice: internals (linked from the plugin's sources), the real
# plugin through the registry, and `taut slice` end to end.
taut_add_test(octomap_slice_tests
  SOURCES synthetic_room.cpp slicer_room_test.cpp inflation_test.cpp slicer_geb079_test.cpp
          octree_file_test.cpp plugin_test.cpp slice_cli_test.cpp
  LIBRARIES taut_octomap_slice_core)
target_compile_options(octomap_slice_tests PRIVATE -Wall -Wextra)
if(TARGET taut_cli)
  add_dependencies(octomap_slice_tests taut_cli)  # the end-to-end tests run bin/taut
endif()

# Benchmark: slicing geb079.bt in the 0.1-1.8 m band (and loading it).
if(TARGET benchmark::benchmark)
  add_executable(octomap_slice_bench octomap_slice_bench.cpp)
  target_link_libraries(octomap_slice_bench PRIVATE taut_octomap_slice_core benchmark::benchmark)
  target_compile_definitions(octomap_slice_bench PRIVATE TAUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(octomap_slice_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endif()
