include(GoogleTest)

# Helpers shared by the tests (map builders, trajectory checks): tests/common.
file(GLOB _common CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/common/*.cpp)
add_library(taut_test_support STATIC ${_common})
target_include_directories(taut_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(taut_test_support PUBLIC taut GTest::gtest)

# LeakSanitizer: fontconfig (cairo's text in PNG pictures) keeps its caches for
# the life of the process by design; tests/lsan.supp names it and nothing else.
set(TAUT_TEST_ENVIRONMENT "")
if(TAUT_SANITIZE)
  set(TAUT_TEST_ENVIRONMENT ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
endif()

# taut_add_test(<name> SOURCES <src>... [LIBRARIES <lib>...])
# One executable per test file; every TEST is its own CTest test. Tests run
# from the source root so that paths like maps/... and configs/... resolve.
function(taut_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE taut GTest::gtest GTest::gtest_main ${ARG_LIBRARIES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    TAUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TAUT_BINARY_DIR="${PROJECT_BINARY_DIR}"
    TAUT_PLUGIN_DIR="${TAUT_PLUGIN_OUTPUT_DIRECTORY}"
    TAUT_CLI="${PROJECT_BINARY_DIR}/bin/taut"
    TAUT_MOCK_PLUGIN_DIR="${PROJECT_BINARY_DIR}/tests/fixtures/plugins")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  add_dependencies(${name} taut_all_plugins taut_mock_plugins)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ${TAUT_TEST_ENVIRONMENT})
endfunction()

# Mock plugins (real shared objects) for the registry and pipeline tests.
add_subdirectory(fixtures)

# tests/unit/<x>_test.cpp: framework unit tests, one executable each.
file(GLOB _unit_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp)
foreach(src IN LISTS _unit_tests)
  get_filename_component(stem ${src} NAME_WE)
  taut_add_test(unit_${stem} SOURCES ${src} LIBRARIES taut_test_support)
endforeach()

# tests/plugins/<plugin>/, tests/integration/ and tests/render/ bring their own CMakeLists.txt.
file(GLOB _test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/plugins/*
     ${CMAKE_CURRENT_SOURCE_DIR}/integration ${CMAKE_CURRENT_SOURCE_DIR}/render)
list(SORT _test_dirs)
foreach(dir IN LISTS _test_dirs)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    get_filename_component(leaf ${dir} NAME)
    file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${dir})  # the checkout's own path may hold "/plugins/"
    if(rel MATCHES "^plugins/" AND NOT TARGET taut_plugin_${leaf})
      continue()  # plugin not built in this tree
    endif()
    add_subdirectory(${dir})
  endif()
endforeach()

# tests/sdk: the contract suites, the module check and the install.
add_subdirectory(sdk)
add_subdirectory(fuzz)

# tests/python: the Python module's pytest suite, when the module is built.
if(TARGET taut_python)
  add_subdirectory(python)
endif()
