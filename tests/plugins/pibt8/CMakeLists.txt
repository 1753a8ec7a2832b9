# The plugin's sources are compiled into the test too, for its internals; the
# registry test loads the built module.
set(_pibt8_dir ${PROJECT_SOURCE_DIR}/plugins/pibt8)
file(GLOB _pibt8_sources CONFIGURE_DEPENDS ${_pibt8_dir}/*.cpp)

taut_add_test(pibt8_test
  SOURCES
    ${_pibt8_sources}
    ${CMAKE_CURRENT_SOURCE_DIR}/chunk_pool_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/disk_rule_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/distance_cache_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/distance_table_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/eager_tables_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/grid_moves_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/guidance_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/held_agents_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/lacam_star_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/one_way_corridors_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/pibt8_fuzz_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/pibt8_plan_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/pibt8_registry_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/refiner_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/straight_order_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/swap_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/table_update_test.cpp)
target_include_directories(pibt8_test PRIVATE ${_pibt8_dir})

# Speed: PIBT steps and LaCAM at 1,000 agents, distance tables per goal.
if(TAUT_BUILD_BENCHMARKS AND NOT TARGET benchmark::benchmark)
  find_package(benchmark QUIET)
endif()
if(TARGET benchmark::benchmark)
  add_executable(pibt8_bench ${_pibt8_sources} ${CMAKE_CURRENT_SOURCE_DIR}/pibt8_bench.cpp)
  target_link_libraries(pibt8_bench PRIVATE taut benchmark::benchmark)
  target_include_directories(pibt8_bench PRIVATE ${_pibt8_dir})
  target_compile_definitions(pibt8_bench PRIVATE TAUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(pibt8_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endif()
