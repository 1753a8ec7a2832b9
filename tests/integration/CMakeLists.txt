taut_add_test(integration_cli_test SOURCES cli_test.cpp LIBRARIES nlohmann_json::nlohmann_json)
add_dependencies(integration_cli_test taut_cli)

# The default pipeline's plan, checked by an independent exact checker written
# in Python (tests/tools/check_plan.py shares no code with taut).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  foreach(instance IN ITEMS "warehouse-20-40-10-2-1;warehouse-20-40-10-2-1-random-3;200;0.45"
                            "Berlin_1_256;Berlin_1_256-random-20;300;0.35")
    list(GET instance 0 map)
    list(GET instance 1 scen)
    list(GET instance 2 agents)
    list(GET instance 3 radius)
    set(out ${CMAKE_CURRENT_BINARY_DIR}/independent_${map}.json)
    add_test(NAME IndependentCheck.${map}
             COMMAND sh -c "'${PROJECT_BINARY_DIR}/bin/taut' plan --map maps/${map}.map --scen maps/${scen}.scen --agents ${agents} --radius ${radius} -q --out '${out}' && '${Python3_EXECUTABLE}' tests/tools/check_plan.py '${out}' maps/${map}.map --require-goals"
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(IndependentCheck.${map} PROPERTIES TIMEOUT 600)
  endforeach()
endif()
taut_add_test(integration_cli_limits_test SOURCES cli_limits_test.cpp LIBRARIES nlohmann_json::nlohmann_json)
add_dependencies(integration_cli_limits_test taut_cli)

# Devices and FIFOs as inputs: refused at once (timeout and memory cap in the test).
taut_add_test(integration_input_file_cli_test SOURCES input_file_cli_test.cpp)
add_dependencies(integration_input_file_cli_test taut_cli)

# Memory limits of the map and OctoMap readers, in process and through the CLI.
if(TARGET taut_octomap_slice_core)
  taut_add_test(integration_resource_limits_test SOURCES resource_limits_test.cpp
                LIBRARIES taut_test_support taut_octomap_slice_core)
  add_dependencies(integration_resource_limits_test taut_cli)
endif()

# taut run: lifelong task streams (tests/integration/run_cli_test.cpp), and one
# executed run checked by the independent checker.
taut_add_test(integration_run_cli_test SOURCES run_cli_test.cpp)
add_dependencies(integration_run_cli_test taut_cli)
if(Python3_Interpreter_FOUND)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/independent_lifelong.json)
  add_test(NAME IndependentCheck.lifelong_warehouse
           COMMAND sh -c "'${PROJECT_BINARY_DIR}/bin/taut' run --map maps/warehouse-20-40-10-2-1.map --agents 80 --tasks random --rate 2 --steps 100 -q --out '${out}' && '${Python3_EXECUTABLE}' tests/tools/check_plan.py '${out}' maps/warehouse-20-40-10-2-1.map"
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(IndependentCheck.lifelong_warehouse PROPERTIES TIMEOUT 600)
  # The warehouse config with guide paths round crowds, on a map it was not tuned for.
  set(out ${CMAKE_CURRENT_BINARY_DIR}/independent_lifelong_guided.json)
  set(guided ${CMAKE_CURRENT_BINARY_DIR}/lifelong_guided.toml)
  add_test(NAME IndependentCheck.lifelong_guided
           COMMAND sh -c "sed 's/^guidance = false/guidance = true\\nguidance_contraflow = 0.0\\nguidance_crowd = 2.0/' configs/lifelong_warehouse.toml > '${guided}' && grep -q '^guidance_crowd = 2.0' '${guided}' && '${PROJECT_BINARY_DIR}/bin/taut' run --config '${guided}' --map maps/warehouse-20-40-10-2-1.map --agents 120 --tasks random --rate 3 --steps 100 -q --out '${out}' && '${PROJECT_BINARY_DIR}/bin/taut' validate '${out}' --map maps/warehouse-20-40-10-2-1.map && '${Python3_EXECUTABLE}' tests/tools/check_plan.py '${out}' maps/warehouse-20-40-10-2-1.map --lanes 0 0"
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(IndependentCheck.lifelong_guided PROPERTIES TIMEOUT 600)
  # The shipped warehouse config (one-way aisles, numbered corridor by corridor)
  # on warehouse-20-40-10-2-1, a map it was not tuned for: the independent
  # checker also checks that no agent went against a lane...
  set(out ${CMAKE_CURRENT_BINARY_DIR}/independent_lifelong_one_way.json)
  add_test(NAME IndependentCheck.lifelong_one_way
           COMMAND sh -c "grep -q '^one_way_corridors = true' configs/lifelong_warehouse.toml && '${PROJECT_BINARY_DIR}/bin/taut' run --config configs/lifelong_warehouse.toml --map maps/warehouse-20-40-10-2-1.map --agents 150 --tasks random --rate 3 --steps 150 -q --out '${out}' && '${PROJECT_BINARY_DIR}/bin/taut' validate '${out}' --map maps/warehouse-20-40-10-2-1.map && '${Python3_EXECUTABLE}' tests/tools/check_plan.py '${out}' maps/warehouse-20-40-10-2-1.map --lanes 0 0"
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(IndependentCheck.lifelong_one_way PROPERTIES TIMEOUT 600)
  # ...and that check can fail: a run without lanes goes against them.
  set(out ${CMAKE_CURRENT_BINARY_DIR}/independent_lifelong_two_way.json)
  set(log ${CMAKE_CURRENT_BINARY_DIR}/independent_lifelong_two_way.txt)
  add_test(NAME IndependentCheck.lanes_check_catches_contraflow
           COMMAND sh -c "'${PROJECT_BINARY_DIR}/bin/taut' run --map maps/warehouse-20-40-10-2-1.map --agents 150 --tasks random --rate 3 --steps 60 -q --out '${out}' || exit 2; '${Python3_EXECUTABLE}' tests/tools/check_plan.py '${out}' maps/warehouse-20-40-10-2-1.map --lanes 0 0 > '${log}'; [ $? -eq 1 ] && grep -q 'against the lane' '${log}'"
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(IndependentCheck.lanes_check_catches_contraflow PROPERTIES TIMEOUT 600)
endif()

# taut bench / report / plan --keep-invalid end to end (mock plugins crash and hang).
taut_add_test(integration_bench_test SOURCES bench_cli_test.cpp
              LIBRARIES nlohmann_json::nlohmann_json taut_test_support)
add_dependencies(integration_bench_test taut_cli)

# No shipped config, README or measurement page names a folder outside the
# repository (benchmarks are downloaded; sweeps take --data).
add_test(NAME Docs.NoPathOutsideTheRepository
         COMMAND sh -c "! grep -rnE '[.][.]/shared|/work/' README.md docs configs plugins maps examples --include=*.md --include=*.toml"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# taut run's report (apps/run_report.cpp) on its own: totals and summary lines.
taut_add_test(integration_run_report_test SOURCES run_report_test.cpp ${PROJECT_SOURCE_DIR}/apps/run_report.cpp
              ${PROJECT_SOURCE_DIR}/apps/progress.cpp LIBRARIES nlohmann_json::nlohmann_json)
target_include_directories(integration_run_report_test PRIVATE ${PROJECT_SOURCE_DIR}/apps)
# What the commands write: through links, into FIFOs, never over their inputs.
taut_add_test(integration_outputs_cli_test SOURCES outputs_cli_test.cpp LIBRARIES taut_test_support)
add_dependencies(integration_outputs_cli_test taut_cli)
taut_add_test(integration_bench_report_errors_test SOURCES bench_report_errors_test.cpp LIBRARIES taut_test_support)
add_dependencies(integration_bench_report_errors_test taut_cli)

# taut bench --slurm: the array task's environment and the job scripts on their
# own, then the command end to end with a stand-in sbatch on PATH.
taut_add_test(integration_slurm_job_test SOURCES slurm_job_test.cpp ${PROJECT_SOURCE_DIR}/apps/slurm_job.cpp
              ${PROJECT_SOURCE_DIR}/apps/slurm_environment.cpp)
target_include_directories(integration_slurm_job_test PRIVATE ${PROJECT_SOURCE_DIR}/apps)
taut_add_test(integration_bench_slurm_test SOURCES bench_slurm_cli_test.cpp LIBRARIES taut_test_support)
add_dependencies(integration_bench_slurm_test taut_cli)
# ...and on a real one-node Slurm (slurm-wlm, munge) started by the test;
# skipped, with the reason, where those are not installed or cannot start.
add_test(NAME SlurmCluster.SweepArrayMergeAndResume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_cluster_test.sh $<TARGET_FILE:taut_cli> ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR}/tests/fixtures/plugins
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(SlurmCluster.SweepArrayMergeAndResume PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 300
                     ${TAUT_TEST_ENVIRONMENT})
