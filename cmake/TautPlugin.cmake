# taut_add_plugin(<name> [RESIDENT] SOURCES <src>... [LIBRARIES <lib>...] [INSTALL_DIR <dir>])
#
# Builds a taut plugin: a MODULE library named taut_<name>.so (the registry
# loads only files named taut_*.so), linked against taut::taut, with hidden
# visibility (only the descriptor is exported) and -z defs (a missing symbol
# fails the link, not the first call). The descriptor's fingerprint is
# compiled in from taut/version.hpp, so a plugin always carries the ABI of the
# headers it was built against.
#
# Works in taut's own tree and, through find_package(taut), out of tree. The
# module goes to TAUT_PLUGIN_OUTPUT_DIRECTORY if set, else to the current
# binary folder; INSTALL_DIR adds an install rule (taut's own plugins install
# to <libdir>/taut/plugins, where the installed taut looks).
#
# RESIDENT marks the module -z nodelete: once loaded it stays mapped until the
# process exits, whatever the registry releases. For plugins that link a
# library with static registrations on the heap (OctoMap's tree-type factory):
# unloading that library would lose the pointers with its data segment, which
# LeakSanitizer rightly reports as a leak, and a reload would register again.
function(taut_add_plugin name)
  cmake_parse_arguments(ARG "RESIDENT" "INSTALL_DIR" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "taut_add_plugin(${name}): no SOURCES")
  endif()
  set(target taut_plugin_${name})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE taut::taut ${ARG_LIBRARIES})
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR})
  if(TAUT_PLUGIN_OUTPUT_DIRECTORY)
    set(out_dir ${TAUT_PLUGIN_OUTPUT_DIRECTORY})
  endif()
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    SUFFIX ".so"
    OUTPUT_NAME taut_${name}
    LIBRARY_OUTPUT_DIRECTORY ${out_dir}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  target_link_options(${target} PRIVATE "LINKER:-z,defs")
  if(ARG_RESIDENT)
    target_link_options(${target} PRIVATE "LINKER:-z,nodelete")
  endif()
  if(TARGET taut_all_plugins)
    add_dependencies(taut_all_plugins ${target})
  endif()
  if(ARG_INSTALL_DIR)
    install(TARGETS ${target} LIBRARY DESTINATION ${ARG_INSTALL_DIR})
  endif()
endfunction()
