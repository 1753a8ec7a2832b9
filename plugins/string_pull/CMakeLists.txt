set(TAUT_STRING_PULL_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/interaction_index.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/string_puller.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/string_pull.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/neighbour_check.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/stretch_timing.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/exact_puller.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/exact_mode.cpp
  CACHE INTERNAL "string_pull plugin sources (its tests compile them too)")
taut_add_plugin(string_pull SOURCES ${TAUT_STRING_PULL_SOURCES}
                INSTALL_DIR ${TAUT_PLUGIN_INSTALL_DIR})
target_compile_options(taut_plugin_string_pull PRIVATE -Wall -Wextra)
