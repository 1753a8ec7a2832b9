# Fuzz targets for the readers (see README.md in this folder).
#
# taut_add_fuzz_target(<name> [LIBRARIES <lib>...]) adds one target from
# targets/<name>.cpp with its seed corpus in <name>/ and its regressions in
# regressions/<name>/:
#   - always: CTest `fuzz_replay_<name>` feeds the seeds and the regressions to
#     the reader (fuzz_replay), as part of the normal suite;
#   - with -DTAUT_FUZZ=ON (clang): the libFuzzer program bin/fuzz_<name>, and
#     CTest `fuzz_short_<name>` runs it for TAUT_FUZZ_SECONDS (label `fuzz`).
set(TAUT_FUZZ_SECONDS 20 CACHE STRING "Seconds per fuzz target in the fuzz_short_* tests")

add_executable(fuzz_replay fuzz_replay.cpp)
target_link_libraries(fuzz_replay PRIVATE taut)
target_include_directories(fuzz_replay PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(fuzz_replay PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
add_custom_target(taut_fuzzers)

function(taut_add_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "LIBRARIES" ${ARGN})
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/targets/${name}.cpp)
  set(dir ${CMAKE_CURRENT_SOURCE_DIR})
  target_sources(fuzz_replay PRIVATE ${src})
  target_link_libraries(fuzz_replay PRIVATE ${ARG_LIBRARIES})
  set(inputs ${dir}/${name})
  if(EXISTS ${dir}/regressions/${name})
    list(APPEND inputs ${dir}/regressions/${name})
  endif()
  add_test(NAME fuzz_replay_${name} COMMAND fuzz_replay ${name} ${inputs} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  if(TAUT_FUZZ)
    add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_main.cpp ${src})
    target_link_libraries(fuzz_${name} PRIVATE taut ${ARG_LIBRARIES})
    target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(fuzz_${name} PRIVATE TAUT_PLUGIN_DIR="${TAUT_PLUGIN_OUTPUT_DIRECTORY}")
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(taut_fuzzers fuzz_${name})
    # New inputs go to the build folder; the seeds in the tree stay as they are.
    set(work ${PROJECT_BINARY_DIR}/fuzz/${name})
    file(MAKE_DIRECTORY ${work}/corpus ${work}/artifacts)
    add_test(NAME fuzz_short_${name}
             COMMAND $<TARGET_FILE:fuzz_${name}> -max_total_time=${TAUT_FUZZ_SECONDS} -timeout=10
                     -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix=${work}/artifacts/
                     ${work}/corpus ${dir}/${name}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(fuzz_short_${name} PROPERTIES LABELS fuzz)
  endif()
endfunction()
target_compile_definitions(fuzz_replay PRIVATE TAUT_PLUGIN_DIR="${TAUT_PLUGIN_OUTPUT_DIRECTORY}")
add_dependencies(fuzz_replay taut_all_plugins)

# One line per reader.
taut_add_fuzz_target(movingai_map)
taut_add_fuzz_target(scenario)
taut_add_fuzz_target(plan_file)
taut_add_fuzz_target(pipeline_toml)
taut_add_fuzz_target(lorr_problem)
taut_add_fuzz_target(floor_events)
if(TARGET taut_octomap_slice_core)
  taut_add_fuzz_target(octree LIBRARIES taut_octomap_slice_core)
endif()
