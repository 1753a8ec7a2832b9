# The "sipp" conflict resolver (see README.md).
set(TAUT_SIPP_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/contact.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/moving_obstacles.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/safe_intervals.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sipp_planner.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/stretch.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/conflict_repair.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sipp_resolver.cpp
  CACHE INTERNAL "sipp plugin sources (its tests compile them too)")
taut_add_plugin(sipp SOURCES ${TAUT_SIPP_SOURCES} INSTALL_DIR ${TAUT_PLUGIN_INSTALL_DIR})
target_compile_options(taut_plugin_sipp PRIVATE -Wall -Wextra)
