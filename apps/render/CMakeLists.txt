# taut render: pictures of plans (SVG, PNG with Cairo, a self-contained HTML
# viewer) and the mapf-visualizer text plan. A static library the taut CLI
# links; the viewer page is embedded from viewer.html at build time.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(ZLIB REQUIRED)

set(_viewer_cpp ${CMAKE_CURRENT_BINARY_DIR}/viewer_template.cpp)
add_custom_command(
  OUTPUT ${_viewer_cpp}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/viewer.html -DOUTPUT=${_viewer_cpp}
          -DSYMBOL=taut::render::kViewerTemplate -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viewer.html ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  COMMENT "Embedding the plan viewer page")

file(GLOB _render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(taut_render STATIC ${_render_sources} ${_viewer_cpp})
target_include_directories(taut_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(taut_render PUBLIC taut PRIVATE PkgConfig::CAIRO ZLIB::ZLIB nlohmann_json::nlohmann_json)
target_compile_options(taut_render PRIVATE -Wall -Wextra)
target_link_libraries(taut_cli PRIVATE taut_render)
