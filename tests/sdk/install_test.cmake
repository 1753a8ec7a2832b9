# cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DPREFIX=... -P install_test.cmake
#
# Installs the build into PREFIX, moves the prefix elsewhere (an install must
# not depend on where it was made), and checks that the moved taut finds its
# plugins and configs relative to itself, from an unrelated folder, with no
# source or build path compiled into it.
cmake_minimum_required(VERSION 3.22)

# check("<condition>" "<message>"): fails the test with the message unless the
# condition (an if() expression) holds.
function(check cond message)
  cmake_language(EVAL CODE "if(NOT (${cond}))\n message(FATAL_ERROR [==[install test: ${message}]==])\nendif()")
endfunction()

file(REMOVE_RECURSE ${PREFIX} ${PREFIX}-moved)
# --strip: debug builds (the sanitizer job's RelWithDebInfo) keep the build
# folder in their debug info, which is not a path the program uses.
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX} --strip
                RESULT_VARIABLE rc OUTPUT_QUIET)
check("rc EQUAL 0" "cmake --install failed (${rc})")
file(RENAME ${PREFIX} ${PREFIX}-moved)
set(P ${PREFIX}-moved)

foreach(f bin/taut include/taut/version.hpp include/taut/plugin/conflict_resolver.hpp
          include/taut/testing/resolver_contract.hpp include/taut/testing/generator_contract.hpp
          include/taut/testing/task_source_contract.hpp include/taut/testing/assigner_contract.hpp
          include/taut/plugin/task_source.hpp include/taut/plugin/task_assigner.hpp
          share/taut/configs/default.toml share/taut/maps/Berlin_1_256.map
          share/taut/maps/geb079.bt)
  check("EXISTS ${P}/${f}" "${f} is not installed")
endforeach()
file(GLOB libtaut ${P}/lib*/libtaut.so ${P}/lib*/*/libtaut.so)
check("libtaut" "libtaut.so is not installed")
get_filename_component(libdir ${libtaut} DIRECTORY)
foreach(plugin pibt8 sipp string_pull octomap_slice)
  check("EXISTS ${libdir}/taut/plugins/taut_${plugin}.so" "plugin ${plugin} is not in <libdir>/taut/plugins")
endforeach()
foreach(f cmake/taut/tautConfig.cmake cmake/taut/tautConfigVersion.cmake cmake/taut/tautTargets.cmake
          cmake/taut/TautPlugin.cmake pkgconfig/taut.pc)
  check("EXISTS ${libdir}/${f}" "${f} is not installed in ${libdir}")
endforeach()

# No source or build folder compiled into the binary or the library. A
# sanitized build is exempt: UndefinedBehaviorSanitizer compiles each check's
# source file name into the program, by design, to name it in its reports.
if(SANITIZE)
  set(path_checked)
else()
  set(path_checked ${P}/bin/taut ${libtaut})
endif()
foreach(bin ${path_checked})
  foreach(dir ${SOURCE_DIR} ${BUILD_DIR})
    file(STRINGS ${bin} hits REGEX "${dir}")
    check("NOT hits" "${bin} contains the path ${dir}: ${hits}")
  endforeach()
endforeach()

# The moved taut, run from an unrelated folder with no plugin path set.
set(ENV{TAUT_PLUGIN_PATH} "")
execute_process(COMMAND ${P}/bin/taut plugins WORKING_DIRECTORY ${P}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
check("rc EQUAL 0" "taut plugins failed: ${out}${err}")
foreach(type pibt8 sipp string_pull octomap_slice)
  string(FIND "${out}" "${libdir}/taut/plugins/taut_${type}.so" at)
  check("at GREATER -1" "the installed taut does not find ${type} in ${libdir}/taut/plugins:\n${out}")
endforeach()
execute_process(COMMAND ${P}/bin/taut plan --map ${P}/share/taut/maps/random-32-32-20.map --random 12
                        --seed 3 --out ${P}/plan.json
                WORKING_DIRECTORY ${P} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
check("rc EQUAL 0" "the installed taut cannot plan with its default config: ${out}${err}")
file(READ ${P}/plan.json plan)
string(FIND "${plan}" "\"reduction\"" at)
check("at GREATER -1" "the default pipeline (with string pulling) did not run:\n${plan}")

# pkg-config, relative to its own file.
find_program(PKG_CONFIG pkg-config)
if(PKG_CONFIG)
  set(ENV{PKG_CONFIG_PATH} ${libdir}/pkgconfig)
  execute_process(COMMAND ${PKG_CONFIG} --cflags --libs taut RESULT_VARIABLE rc OUTPUT_VARIABLE flags
                  ERROR_VARIABLE err)
  check("rc EQUAL 0" "pkg-config taut failed: ${err}")
  file(REAL_PATH ${P}/include inc)
  string(FIND "${flags}" "include" at)
  check("at GREATER -1" "pkg-config gives no include folder: ${flags}")
  string(FIND "${flags}" "-ltaut" at)
  check("at GREATER -1" "pkg-config gives no -ltaut: ${flags}")
endif()
file(REMOVE_RECURSE ${P})
message(STATUS "install test: ok (${P})")
