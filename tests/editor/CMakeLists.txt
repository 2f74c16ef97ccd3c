# Editor tests: scripted sessions of the real voxflow-editor window under
# Xvfb (xvfb-run -a), labelled `editor`. A test exits 77 (reported as
# skipped) when xvfb-run is not installed.
add_executable(voxflow_image_compare image_compare.cpp)
target_link_libraries(voxflow_image_compare PRIVATE voxflow::core)

file(GLOB editor_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.sh)
list(FILTER editor_tests EXCLUDE REGEX "/(lib|x_input)\\.sh$")
foreach(script IN LISTS editor_tests)
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME editor.${name}
           COMMAND bash ${script} ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${PROJECT_SOURCE_DIR})
  set_tests_properties(editor.${name} PROPERTIES LABELS editor SKIP_RETURN_CODE 77 TIMEOUT 600)
endforeach()
