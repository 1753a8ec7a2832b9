# The SDK: contract suites on the shipped plugins and on deliberately broken
# ones, the module check, and an install into a temporary prefix.
taut_add_test(sdk_shipped_contracts_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/shipped_contracts_test.cpp
              LIBRARIES taut::testing)
taut_add_test(sdk_contract_mocks_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/contract_mocks_test.cpp
              LIBRARIES taut::testing)
taut_add_test(sdk_module_check_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/module_check_test.cpp)

# cmake --install into a fresh prefix, then the installed taut, found plugins
# and configs relative to itself, and the package files.
add_test(NAME sdk_install_test
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 "-DSANITIZE=${TAUT_SANITIZE}"
                 -DPREFIX=${PROJECT_BINARY_DIR}/tests/install-prefix -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(sdk_install_test PROPERTIES TIMEOUT 300 RESOURCE_LOCK install_prefix)
taut_add_test(sdk_stage_stats_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/stage_stats_test.cpp
              LIBRARIES taut::testing)
taut_add_test(sdk_custom_lifelong_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/custom_lifelong_test.cpp)
add_dependencies(sdk_custom_lifelong_test taut_cli)
