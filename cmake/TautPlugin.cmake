# taut_add_plugin(<name> [RESIDENT] SOURCES <src>... [LIBRARIES <lib>...])
#
# Builds a taut plugin as a MODULE library named taut_<name>.so in the plugin
# directory, with hidden visibility and no undefined symbols. A plugin links
# the framework only (taut::taut); it must not reach into framework/src.
#
# RESIDENT marks the module -z nodelete: once loaded it stays mapped until the
# process exits, whatever the registry releases. For plugins that link a
# library with static registrations on the heap (OctoMap's tree-type factory):
# unloading that library would lose the pointers with its data segment, which
# LeakSanitizer rightly reports as a leak, and a reload would register again.
function(taut_add_plugin name)
  cmake_parse_arguments(ARG "RESIDENT" "" "SOURCES;LIBRARIES" ${ARGN})
  set(target taut_plugin_${name})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE taut::taut ${ARG_LIBRARIES})
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    OUTPUT_NAME taut_${name}
    LIBRARY_OUTPUT_DIRECTORY ${TAUT_PLUGIN_OUTPUT_DIRECTORY}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  target_link_options(${target} PRIVATE "LINKER:-z,defs")
  if(ARG_RESIDENT)
    target_link_options(${target} PRIVATE "LINKER:-z,nodelete")
  endif()
  add_dependencies(taut_all_plugins ${target})
endfunction()
