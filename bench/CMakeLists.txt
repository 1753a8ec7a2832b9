# bench/<x>_bench.cpp: one Google Benchmark program each, in build/bench/.
# Run from the source root (they read maps/...). Not part of the test suite.
file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src IN LISTS _benches)
  get_filename_component(stem ${src} NAME_WE)
  add_executable(${stem} ${src})
  target_link_libraries(${stem} PRIVATE taut benchmark::benchmark)
  target_include_directories(${stem} PRIVATE ${PROJECT_SOURCE_DIR}/bench)
  target_compile_definitions(${stem} PRIVATE TAUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             TAUT_PLUGIN_DIR="${TAUT_PLUGIN_OUTPUT_DIRECTORY}")
  set_target_properties(${stem} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
  add_dependencies(${stem} taut_all_plugins)
endforeach()
