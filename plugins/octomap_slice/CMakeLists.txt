# octomap_slice: a graph source that slices an OctoMap into a 2-D grid.
# OctoMap (Debian: liboctomap-dev) is linked into this plugin only.
find_package(octomap 1.9 REQUIRED)

# The slicing code as a static library, shared by the plugin and its tests.
add_library(taut_octomap_slice_core STATIC octree_file.cpp octree_slicer.cpp inflation.cpp)
target_include_directories(taut_octomap_slice_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(taut_octomap_slice_core SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(taut_octomap_slice_core PUBLIC taut::taut ${OCTOMAP_LIBRARIES})
target_compile_options(taut_octomap_slice_core PRIVATE -Wall -Wextra)
set_target_properties(taut_octomap_slice_core PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# RESIDENT: liboctomap registers every tree type at load time, in a heap map
# reachable only from its own data segment; unloading it would leak that map
# (LeakSanitizer reports 2,840 bytes at every exit). Kept loaded instead.
taut_add_plugin(octomap_slice RESIDENT SOURCES octomap_slice_source.cpp
                LIBRARIES taut_octomap_slice_core INSTALL_DIR ${TAUT_PLUGIN_INSTALL_DIR})
target_compile_options(taut_plugin_octomap_slice PRIVATE -Wall -Wextra)
