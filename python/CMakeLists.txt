# `import voxflow`: a pybind11 module over the same shared libraries the CLI
# uses, laid out as a package in build/python/voxflow (PYTHONPATH=build/python).
#
#   voxflow_python    (static)  Python processors, numpy <-> Image/Volume,
#                               VolumeInput; linked into the module and into
#                               the CLI/editor when they embed Python (--python).
#                               Static: its API has pybind11 types, which
#                               pybind11 keeps hidden, so it cannot be exported
#                               from a shared library. Its code has no state
#                               of its own; the voxflow libraries are shared.
#   _voxflow          (module)  the bindings
#   voxflow_python_embed (static) runs a --python FILE in the CLI and editor
include(GNUInstallDirs)
set(VOXFLOW_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/voxflow)
set(VOXFLOW_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
    CACHE STRING "Where cmake --install puts the voxflow package, relative to the prefix")
set(VOXFLOW_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "The interpreter of the module and its tests")
get_filename_component(bin_dir ${Python3_EXECUTABLE} DIRECTORY)
set(VOXFLOW_PYTHON_BIN_DIR ${bin_dir} CACHE INTERNAL "")

file(GLOB VOXFLOW_PYTHON_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_library(voxflow_python STATIC ${VOXFLOW_PYTHON_CORE_SOURCES})
set_target_properties(voxflow_python PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden)
target_include_directories(voxflow_python PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# pybind11::pybind11, not libpython: the interpreter is whoever loads us (the
# python3 process, or the CLI that embeds it).
target_link_libraries(voxflow_python PUBLIC voxflow::processors voxflow::ports pybind11::pybind11)

file(GLOB VOXFLOW_PYTHON_MODULE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/module/*.cpp)
pybind11_add_module(voxflow_python_module MODULE ${VOXFLOW_PYTHON_MODULE_SOURCES})
target_link_libraries(voxflow_python_module PRIVATE voxflow_python PNG::PNG)
target_compile_definitions(voxflow_python_module PRIVATE VOXFLOW_VERSION="${PROJECT_VERSION}")
set_target_properties(voxflow_python_module PROPERTIES
  OUTPUT_NAME _voxflow
  LIBRARY_OUTPUT_DIRECTORY ${VOXFLOW_PYTHON_PACKAGE_DIR}
  # build/python/voxflow -> build/lib; <site-packages>/voxflow -> <prefix>/lib
  BUILD_RPATH "$ORIGIN/../../lib"
  INSTALL_RPATH "$ORIGIN/../../..")

# The pure-Python half of the package, copied next to the module.
file(GLOB VOXFLOW_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/voxflow/*.py)
set(copied)
foreach(f IN LISTS VOXFLOW_PYTHON_FILES)
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${VOXFLOW_PYTHON_PACKAGE_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${VOXFLOW_PYTHON_PACKAGE_DIR}/${name}
                     DEPENDS ${f})
  list(APPEND copied ${VOXFLOW_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(voxflow_python_files DEPENDS ${copied})
add_dependencies(voxflow_python_module voxflow_python_files)

# Type stubs of the extension (_voxflow.pyi, py.typed), generated from the
# built module (tools/make_stubs.py) so they always describe it; mypy
# checks them in tests/python/test_stubs.py.
set(VOXFLOW_PYTHON_STUBS ${VOXFLOW_PYTHON_PACKAGE_DIR}/_voxflow.pyi)
add_custom_command(OUTPUT ${VOXFLOW_PYTHON_STUBS} ${VOXFLOW_PYTHON_PACKAGE_DIR}/py.typed
                   COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/make_stubs.py ${VOXFLOW_PYTHON_PACKAGE_DIR}
                   DEPENDS voxflow_python_module ${copied} ${CMAKE_CURRENT_SOURCE_DIR}/tools/make_stubs.py
                   COMMENT "Generating the voxflow type stubs")
add_custom_target(voxflow_python_stubs ALL DEPENDS ${VOXFLOW_PYTHON_STUBS})

# `ninja python` builds everything `import voxflow` needs.
add_custom_target(python DEPENDS voxflow_python_module voxflow_python_stubs)

file(GLOB VOXFLOW_PYTHON_EMBED_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/embed/*.cpp)
add_library(voxflow_python_embed STATIC ${VOXFLOW_PYTHON_EMBED_SOURCES})
target_link_libraries(voxflow_python_embed PUBLIC voxflow_python pybind11::embed)
target_compile_definitions(voxflow_python_embed PRIVATE
  VOXFLOW_PYTHON_BUILD_DIR="${CMAKE_BINARY_DIR}/python"
  VOXFLOW_PYTHON_INSTALL_DIR="${VOXFLOW_PYTHON_INSTALL_DIR}")
# The CLI and editor run the module from the package, so they need it built.
add_dependencies(voxflow_python_embed voxflow_python_module)

install(TARGETS voxflow_python_module LIBRARY DESTINATION ${VOXFLOW_PYTHON_INSTALL_DIR}/voxflow)
install(FILES ${VOXFLOW_PYTHON_FILES} ${VOXFLOW_PYTHON_STUBS} ${VOXFLOW_PYTHON_PACKAGE_DIR}/py.typed
        DESTINATION ${VOXFLOW_PYTHON_INSTALL_DIR}/voxflow)
