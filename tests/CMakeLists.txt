find_package(GTest REQUIRED)
include(GoogleTest)
add_subdirectory(plugins)

# A few test executables rather than one per file: the engine's tests
# (tests/unit, tests/gl) and each module's (processors/<module>/tests/unit
# and tests/gl) are one executable each, and ctest still lists every case
# (`ctest -R Evaluator`, `ctest -L unit`). Build one with e.g.
# `ninja perception_unit_tests && build/bin/perception_unit_tests`.
function(voxflow_add_tests target label dir)
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${target} ${sources})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE voxflow::processors voxflow::ports GTest::gmock GTest::gtest_main)
  target_precompile_headers(${target} PRIVATE <gtest/gtest.h> <nlohmann/json.hpp> <glm/glm.hpp>)
  target_compile_definitions(${target} PRIVATE
    VOXFLOW_PLUGIN_DIR="${CMAKE_LIBRARY_OUTPUT_DIRECTORY}"
    VOXFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VOXFLOW_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_dependencies(${target} ${VOXFLOW_TEST_PLUGINS})
  gtest_discover_tests(${target} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

# Unit tests need no GL context; GL tests make a headless EGL context on
# Mesa llvmpipe and are labelled `gl` so they can be run apart (ctest -L gl).
set(VOXFLOW_MODULES base phantoms volume perception geometry medical_io labels)
voxflow_add_tests(unit_tests unit ${CMAKE_CURRENT_SOURCE_DIR}/unit)
# The editor's undo history and histograms are plain C++ (no window): unit tests.
target_sources(unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/app/editor/undo_stack.cpp ${PROJECT_SOURCE_DIR}/app/editor/histogram.cpp)
target_include_directories(unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/app/editor)
foreach(module IN LISTS VOXFLOW_MODULES)
  voxflow_add_tests(${module}_unit_tests unit ${PROJECT_SOURCE_DIR}/processors/${module}/tests/unit)
endforeach()
if(VOXFLOW_BUILD_GL_TESTS)
  voxflow_add_tests(gl_tests gl ${CMAKE_CURRENT_SOURCE_DIR}/gl)
  foreach(module IN LISTS VOXFLOW_MODULES)
    voxflow_add_tests(${module}_gl_tests gl ${PROJECT_SOURCE_DIR}/processors/${module}/tests/gl)
  endforeach()
endif()

# CLI tests: run the real binaries the way a user does.
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script IN LISTS cli_tests)
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name}
           COMMAND bash ${script} ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endforeach()
# It needs mpirun and a voxflow built with MPI, and says SKIP (77) without.
set_tests_properties(cli.distributed PROPERTIES SKIP_RETURN_CODE 77)

# The bad-input catalogue (tests/robustness/*.sh, see lib.sh there): hostile
# inputs to the real binaries, each with its exit code, message and bounds.
file(GLOB robustness_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/robustness/*.sh)
list(FILTER robustness_tests EXCLUDE REGEX "/lib\\.sh$")
foreach(script IN LISTS robustness_tests)
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME robustness.${name}
           COMMAND bash ${script} ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${PROJECT_SOURCE_DIR})
  set_tests_properties(robustness.${name} PROPERTIES LABELS robustness)
endforeach()

# Sort-last compositing over MPI with 2, 3 and 4 ranks, where MPI was found
# (processors/distributed/); skipped where mpirun is absent.
if(TARGET sortlast_mpi_check)
  add_test(NAME mpi.sortlast_compositing
           COMMAND bash ${PROJECT_SOURCE_DIR}/processors/distributed/tests/run_mpi_check.sh
                   $<TARGET_FILE:sortlast_mpi_check>)
  set_tests_properties(mpi.sortlast_compositing PROPERTIES LABELS mpi SKIP_RETURN_CODE 77 TIMEOUT 400)
endif()

# Python tests, examples and notebook (tests/python), where the module is built.
if(TARGET voxflow_python_module)
  add_subdirectory(python)
endif()

# Editor tests: scripted sessions in a real window under Xvfb (tests/editor).
if(VOXFLOW_BUILD_EDITOR AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/editor/CMakeLists.txt)
  add_subdirectory(editor)
endif()

# The plugin SDK end to end (tests/sdk/sdk_check.sh): install, scaffold and
# build against the prefix, the out-of-tree example, the .deb. Label `sdk`.
add_test(NAME sdk.install_scaffold_example_deb
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sdk/sdk_check.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(sdk.install_scaffold_example_deb PROPERTIES LABELS sdk TIMEOUT 1500)

# The medical_io tests write DICOM files with GDCM's writer and call the
# readers' own headers, which name GDCM and nifticlib types.
find_package(GDCM REQUIRED)
target_include_directories(medical_io_unit_tests SYSTEM PRIVATE ${GDCM_INCLUDE_DIRS} ${NIFTI_INCLUDE_DIR})
target_link_libraries(medical_io_unit_tests PRIVATE gdcmMSFF ${NIFTI2_LIBRARY} ${ZNZ_LIBRARY})
