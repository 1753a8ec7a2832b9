# Sanitizer and fuzzing builds.
#
#   -DTAUT_SANITIZE=address,undefined   every target (framework, plugins, apps,
#                                       tests) built with these sanitizers at -O1 -g,
#                                       frame pointers kept, and UBSan errors fatal.
#   -DTAUT_FUZZ=ON                      the libFuzzer harnesses in tests/fuzz
#                                       (clang only; implies address,undefined and
#                                       adds coverage instrumentation everywhere).
#
# The options are set for the whole tree so that a plugin loaded at run time is
# instrumented like the program that loads it. Use a separate build folder for
# each (build-asan, build-fuzz): the flags are not meant to be mixed with a
# Release build's objects.
set(TAUT_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined (empty: none)")
option(TAUT_FUZZ "Build the libFuzzer harnesses in tests/fuzz (needs clang)" OFF)

if(TAUT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TAUT_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  if(NOT TAUT_SANITIZE)
    set(TAUT_SANITIZE address,undefined)
  endif()
endif()

if(TAUT_SANITIZE)
  set(_taut_san -fsanitize=${TAUT_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  # -O1 keeps the suite fast enough while the reports keep their line numbers.
  add_compile_options(${_taut_san} -O1 -g)
  add_link_options(${_taut_san})
  if(TAUT_FUZZ)
    # Coverage for libFuzzer in every object; only the harnesses link its main.
    add_compile_options(-fsanitize=fuzzer-no-link)
    add_link_options(-fsanitize=fuzzer-no-link)
  endif()
  message(STATUS "taut: sanitizers ${TAUT_SANITIZE}")
endif()
