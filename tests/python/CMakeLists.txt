# The Python module's tests (pytest), run by ctest with the build tree's
# package on PYTHONPATH and the built command line in TAUT_CLI.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE _no_pytest
                OUTPUT_QUIET ERROR_QUIET)
if(_no_pytest)
  message(STATUS "Python tests: not registered (needs python3-pytest and python3-numpy)")
  return()
endif()
add_test(NAME python_tests
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(python_tests PROPERTIES
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;TAUT_CLI=${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}/taut;TAUT_BUILD_DIR=${PROJECT_BINARY_DIR}"
  RESOURCE_LOCK install_prefix
  TIMEOUT 900)
