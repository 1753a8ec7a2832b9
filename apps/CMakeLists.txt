file(GLOB TAUT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(taut_cli ${TAUT_APP_SOURCES})
set_target_properties(taut_cli PROPERTIES OUTPUT_NAME taut BUILD_RPATH "\$ORIGIN/${TAUT_LIB_RELATIVE_DIR}"
                                          INSTALL_RPATH "\$ORIGIN/${TAUT_LIB_RELATIVE_DIR}")
target_link_libraries(taut_cli PRIVATE taut CLI11::CLI11 nlohmann_json::nlohmann_json
                                       tomlplusplus::tomlplusplus)
target_compile_options(taut_cli PRIVATE -Wall -Wextra)
add_dependencies(taut_cli taut_all_plugins)
# Configs and maps relative to the binary (no source path compiled in).
target_compile_definitions(taut_cli PRIVATE TAUT_DATA_RELATIVE_DIR="${TAUT_DATA_RELATIVE_DIR}")
add_subdirectory(render)
add_subdirectory(python)
