# taut render and the mapf-vis export: the pictures are decoded and checked
# pixel by pixel (PNG via Cairo, the viewer via screenshots in headless
# Chromium; those tests skip when Chromium is not installed).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(ZLIB REQUIRED)
foreach(name IN ITEMS render_static mapf_vis viewer_page viewer_chromium plan_map)
  taut_add_test(render_${name}_test SOURCES ${name}_test.cpp render_test_support.cpp
                LIBRARIES taut_render taut_test_support PkgConfig::CAIRO ZLIB::ZLIB nlohmann_json::nlohmann_json)
  add_dependencies(render_${name}_test taut_cli)
endforeach()
