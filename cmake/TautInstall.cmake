# Install and export rules: `cmake --install build --prefix P` gives
#   P/bin/taut                          the command line
#   P/<libdir>/libtaut.so*              the framework
#   P/<libdir>/libtaut_testing.a        the plugin contract suites (if GoogleTest was found):
#                                       graph source, generator, smoother, resolver, task
#                                       source, assigner (include/taut/testing/*_contract.hpp)
#   P/<libdir>/taut/plugins/taut_*.so   the shipped plugins
#   P/include/taut/...                  public headers, with the generated version.hpp
#   P/<datadir>/taut/{configs,maps}     pipelines and the maps they name
#   P/<datadir>/taut/report/plots.py    taut report's plots (matplotlib)
#   P/<libdir>/cmake/taut/              find_package(taut): taut::taut, taut::testing, taut_add_plugin
#   P/<libdir>/pkgconfig/taut.pc        for builds without CMake
# The build tree mirrors the data layout (build/<datadir>/taut links to the
# sources' configs/ and maps/), so build/bin/taut finds them the same way.
include(CMakePackageConfigHelpers)

foreach(dir configs maps)
  set(link ${PROJECT_BINARY_DIR}/${TAUT_DATA_INSTALL_DIR}/${dir})
  if(NOT EXISTS ${link})
    file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/${TAUT_DATA_INSTALL_DIR})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${dir} ${link} SYMBOLIC)
  endif()
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${TAUT_DATA_INSTALL_DIR}/${dir})
endforeach()
# taut report's plotting script: <datadir>/taut/report/plots.py.
set(link ${PROJECT_BINARY_DIR}/${TAUT_DATA_INSTALL_DIR}/report)
if(NOT EXISTS ${link})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/apps/report ${link} SYMBOLIC)
endif()
install(PROGRAMS ${PROJECT_SOURCE_DIR}/apps/report/plots.py DESTINATION ${TAUT_DATA_INSTALL_DIR}/report)

install(TARGETS taut_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS taut EXPORT tautTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT tautTargets NAMESPACE taut:: DESTINATION ${TAUT_CMAKE_INSTALL_DIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/framework/include/taut DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_BINARY_DIR}/framework/include/taut/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/taut)
if(TARGET taut_testing)
  install(TARGETS taut_testing EXPORT tautTestingTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT tautTestingTargets NAMESPACE taut:: DESTINATION ${TAUT_CMAKE_INSTALL_DIR})
endif()

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/tautConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/tautConfig.cmake
  INSTALL_DESTINATION ${TAUT_CMAKE_INSTALL_DIR}
  PATH_VARS TAUT_PLUGIN_INSTALL_DIR TAUT_DATA_INSTALL_DIR CMAKE_INSTALL_BINDIR)
# 0.x: a minor release may change the plugin ABI, so 0.1 accepts 0.1.* only.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/tautConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/tautConfig.cmake
              ${PROJECT_BINARY_DIR}/cmake/tautConfigVersion.cmake
              ${CMAKE_CURRENT_LIST_DIR}/TautPlugin.cmake
        DESTINATION ${TAUT_CMAKE_INSTALL_DIR})

# pkg-config: relative to the .pc file, so a moved prefix still works.
file(RELATIVE_PATH TAUT_PC_TO_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
configure_file(${CMAKE_CURRENT_LIST_DIR}/taut.pc.in ${PROJECT_BINARY_DIR}/cmake/taut.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/cmake/taut.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
