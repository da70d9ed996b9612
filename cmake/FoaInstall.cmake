# Installs the libraries, their headers and a CMake package of four
# components, each of which finds only its own dependencies:
#   find_package(foa REQUIRED COMPONENTS core)            # Eigen, spdlog, nlohmann-json, oneTBB
#   find_package(foa REQUIRED COMPONENTS core filters plugins)   # + Ceres, Highway, CBC
#   find_package(foa REQUIRED)                            # all four, + yaml-cpp, cairo
#   target_link_libraries(app PRIVATE foa::core foa::filters foa::plugins)
# reads the same in a consumer as in this tree (foaConfig.cmake.in).
include(CMakePackageConfigHelpers)

set(foa_core_targets foa_core foa_io)
set(foa_filters_targets foa_filters)
# Each plugin folder's headers are installed by its foa_add_plugin() call.
get_property(foa_plugin_targets GLOBAL PROPERTY FOA_PLUGIN_TARGETS)
set(foa_plugins_targets foa_plugins ${foa_plugin_targets})
set(foa_simulation_targets ${FOA_SIMULATION_TARGETS})  # simulation/CMakeLists.txt

set(FOA_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/foa)
foreach(component core filters plugins simulation)
  install(TARGETS ${foa_${component}_targets} EXPORT foa_${component}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT foa_${component} NAMESPACE foa:: FILE foa-${component}-targets.cmake
          DESTINATION ${FOA_CMAKE_DIR})
endforeach()

install(DIRECTORY ${PROJECT_SOURCE_DIR}/libfoa/include/ ${PROJECT_SOURCE_DIR}/filters/include/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# Each simulation folder's public headers; src/internal/ stays behind.
foreach(library IN LISTS FOA_SIMULATION_LIBRARIES)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/simulation/${library}/include/
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
if(TARGET foa_cli)
  install(TARGETS foa_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/foaConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/foaConfig.cmake
                              INSTALL_DESTINATION ${FOA_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/foaConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/foaConfig.cmake ${PROJECT_BINARY_DIR}/foaConfigVersion.cmake
        DESTINATION ${FOA_CMAKE_DIR})
