# Installs the libraries, their headers and a CMake package, so that
#   find_package(foa REQUIRED)
#   target_link_libraries(app PRIVATE foa::core foa::plugins foa::io)
#   target_link_libraries(sim PRIVATE foa::simulation)   # the demo and experiments
# reads the same in a consumer as in this tree.
include(CMakePackageConfigHelpers)

set(FOA_PLUGIN_FOLDERS metrics greedy two_local three_local exact lagrangian loader
    geometric line line_greedy match_assign line_ptas circle)
set(foa_installed_targets foa_core foa_filters foa_io foa_plugins foa_simulation
    foa_simulation_world foa_simulation_pictures foa_simulation_demo foa_simulation_experiment)
foreach(folder IN LISTS FOA_PLUGIN_FOLDERS)
  list(APPEND foa_installed_targets foa_plugin_${folder})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/plugins/${folder}/
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/foa/plugins/${folder}
          FILES_MATCHING PATTERN "*.h")
endforeach()

install(TARGETS ${foa_installed_targets} EXPORT foaTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/libfoa/include/ ${PROJECT_SOURCE_DIR}/filters/include/
                  ${PROJECT_SOURCE_DIR}/simulation/include/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_SOURCE_DIR}/plugins/builtins.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/foa/plugins)
if(TARGET foa_cli)
  install(TARGETS foa_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

set(FOA_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/foa)
install(EXPORT foaTargets NAMESPACE foa:: DESTINATION ${FOA_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/foaConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/foaConfig.cmake
                              INSTALL_DESTINATION ${FOA_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/foaConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/foaConfig.cmake ${PROJECT_BINARY_DIR}/foaConfigVersion.cmake
        DESTINATION ${FOA_CMAKE_DIR})
