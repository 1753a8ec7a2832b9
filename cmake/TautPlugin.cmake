# taut_add_plugin(<name> SOURCES <src>...)
#
# Builds a taut plugin as a MODULE library named taut_<name>.so in the plugin
# directory, with hidden visibility and no undefined symbols. A plugin links
# the framework only (taut::taut); it must not reach into framework/src.
function(taut_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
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
  add_dependencies(taut_all_plugins ${target})
endfunction()
