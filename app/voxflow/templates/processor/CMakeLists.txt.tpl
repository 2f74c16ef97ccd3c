# @TITLE@: a Voxflow plugin (written by `voxflow new-processor`).
cmake_minimum_required(VERSION 3.25)
project(@SNAKE@ LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(voxflow @VERSION_MM@ REQUIRED)

# The plugin: a shared module with the entry point of src/plugin.cpp@SHADER_NOTE@.
voxflow_add_plugin(@SNAKE@
  SOURCES src/@SNAKE@.cpp src/plugin.cpp@SHADERS@)

# Its test loads the built plugin the way `voxflow` does and runs it.
enable_testing()
find_package(GTest REQUIRED)
add_executable(test_@SNAKE@ tests/test_@SNAKE@.cpp)
target_link_libraries(test_@SNAKE@ PRIVATE voxflow::processors GTest::gtest_main)
target_compile_definitions(test_@SNAKE@ PRIVATE PLUGIN_FILE="$<TARGET_FILE:@SNAKE@>")
add_dependencies(test_@SNAKE@ @SNAKE@)
add_test(NAME @SNAKE@ COMMAND test_@SNAKE@)

# Installing: `cmake --install build --prefix P` puts the plugin into
# P/lib/voxflow/plugins, where a Voxflow installed under P finds it
# (voxflow_PLUGIN_INSTALL_RELATIVE_DIR is relative to the prefix).
install(TARGETS @SNAKE@ LIBRARY DESTINATION ${voxflow_PLUGIN_INSTALL_RELATIVE_DIR})

# Packaging: `cpack -G DEB --config build/CPackConfig.cmake` makes a .deb
# that installs the plugin, stripped, into /usr/lib/voxflow/plugins and
# depends on a Voxflow that loads plugins of this ABI: Voxflow's package
# provides voxflow-plugin-abi-<N>. Set your own version and contact.
string(REPLACE "_" "-" package_name "voxflow-plugin-@SNAKE@")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME ${package_name})
set(CPACK_PACKAGE_VERSION 1.0.0)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "@TITLE@: a Voxflow plugin")
set(CPACK_PACKAGE_CONTACT "The author <author@example.org>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "voxflow-plugin-abi-${voxflow_PLUGIN_ABI_VERSION}")
include(CPack)
