taut_add_plugin(pibt8 SOURCES
  chunk_pool.cpp
  distance_cache.cpp
  distance_table.cpp
  huge_buffer.cpp
  grid_moves.cpp
  guidance.cpp
  lacam.cpp
  lacam_star.cpp
  move_table.cpp
  occupancy_index.cpp
  pibt.cpp
  pibt8.cpp
  priorities.cpp
  refiner.cpp
  space_time_astar.cpp
  swap.cpp
  table_update.cpp
  LIBRARIES Threads::Threads
  INSTALL_DIR ${TAUT_PLUGIN_INSTALL_DIR})
target_compile_options(taut_plugin_pibt8 PRIVATE -Wall -Wextra)
