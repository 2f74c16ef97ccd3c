# Installing and packaging (docs/plugins.md):
#   cmake --install build --prefix P   puts under P (GNUInstallDirs layout)
#     bin/voxflow, bin/voxflow-editor
#     lib/libvoxflow-{core,gl,processors}.so*      RUNPATH $ORIGIN/../lib: the tree can move
#     lib/voxflow/plugins/                           searched by voxflow at run time
#     include/voxflow/...                            core, gl and port headers
#     include/voxflow/processors/...                 the standard processors' headers
#     share/voxflow/shaders/...                      the standard shaders (for VOXFLOW_SHADER_DIR)
#     lib/cmake/voxflow/                             voxflowConfig.cmake, version file, targets,
#                                                    VoxflowPlugin.cmake, EmbedShaders*.cmake
#   cpack -G DEB (in build/)            voxflow_<version>_amd64.deb (component runtime) and
#                                       voxflow-dev_<version>_amd64.deb (component dev)
include(CMakePackageConfigHelpers)

set(VOXFLOW_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/voxflow/plugins)
set(VOXFLOW_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/voxflow)
file(STRINGS ${PROJECT_SOURCE_DIR}/framework/voxflow/plugin/module.h abi_line REGEX "kPluginAbiVersion = [0-9]+")
string(REGEX REPLACE ".*= ([0-9]+).*" "\\1" VOXFLOW_PLUGIN_ABI_VERSION "${abi_line}")

install(TARGETS voxflow_core voxflow_gl voxflow_processors EXPORT voxflowTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime NAMELINK_COMPONENT dev
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS voxflow RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
if(TARGET voxflow-editor)
  install(TARGETS voxflow-editor RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
endif()
install(DIRECTORY DESTINATION ${VOXFLOW_PLUGIN_INSTALL_DIR} COMPONENT runtime)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/framework/voxflow/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/voxflow
        COMPONENT dev FILES_MATCHING PATTERN "*.h")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/ports/voxflow/ports/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/voxflow/ports
        COMPONENT dev FILES_MATCHING PATTERN "*.h")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/processors/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/voxflow/processors
        COMPONENT dev FILES_MATCHING PATTERN "*.h")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/processors/ DESTINATION ${CMAKE_INSTALL_DATADIR}/voxflow/shaders
        COMPONENT runtime FILES_MATCHING PATTERN "*.vert" PATTERN "*.frag" PATTERN "*.glsl")

install(EXPORT voxflowTargets NAMESPACE voxflow:: DESTINATION ${VOXFLOW_CMAKE_INSTALL_DIR} COMPONENT dev)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/voxflowConfig.cmake.in
  ${PROJECT_BINARY_DIR}/voxflowConfig.cmake
  INSTALL_DESTINATION ${VOXFLOW_CMAKE_INSTALL_DIR}
  PATH_VARS VOXFLOW_PLUGIN_INSTALL_DIR)
# Before 1.0 a minor version may change the plugin ABI: 0.2 accepts 0.2.x only.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/voxflowConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/voxflowConfig.cmake ${PROJECT_BINARY_DIR}/voxflowConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/VoxflowPlugin.cmake ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
              ${PROJECT_SOURCE_DIR}/cmake/EmbedShadersScript.cmake
        DESTINATION ${VOXFLOW_CMAKE_INSTALL_DIR} COMPONENT dev)

# Debian packages. Dependencies of the runtime package come from
# dpkg-shlibdeps; Voxflow's own libraries are found in the build tree.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME voxflow)
set(CPACK_PACKAGE_VENDOR "Voxflow")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Dataflow framework for medical volume visualization")
set(CPACK_PACKAGE_CONTACT "Voxflow maintainers <voxflow@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME voxflow)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
# What a plugin's package depends on (the scaffold's recipe): any Voxflow
# that loads plugins of this ABI number.
set(CPACK_DEBIAN_RUNTIME_PACKAGE_PROVIDES "voxflow-plugin-abi-${VOXFLOW_PLUGIN_ABI_VERSION}")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS ${CMAKE_LIBRARY_OUTPUT_DIRECTORY})
set(CPACK_DEBIAN_DEV_PACKAGE_NAME voxflow-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS
    "voxflow (= ${PROJECT_VERSION}), nlohmann-json3-dev, libglm-dev, libgl-dev, libegl-dev, cmake (>= 3.25)")
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION "voxflow and voxflow-editor, the libraries and the standard shaders")
set(CPACK_COMPONENT_DEV_DESCRIPTION "headers and the CMake package for writing Voxflow plugins")
include(CPack)
