# The plugin's sources are compiled into sipp_test for its internals; the
# contract and stress tests load the built module through the registry.
taut_add_test(sipp_test
  SOURCES
    ${TAUT_SIPP_SOURCES}
    ${CMAKE_CURRENT_SOURCE_DIR}/safe_intervals_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/geometry_pieces_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/sipp_planner_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/stretch_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/resolver_cases_test.cpp
  LIBRARIES taut::testing taut_test_support)
target_include_directories(sipp_test PRIVATE ${PROJECT_SOURCE_DIR}/plugins/sipp)

taut_add_test(sipp_contract_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sipp_contract_test.cpp
  LIBRARIES taut::testing)

taut_add_test(sipp_stress_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sipp_stress_test.cpp
  LIBRARIES taut::testing)
