# An example plugin: its own shared library with one processor, loaded at
# run time with `voxflow --plugin build/lib/libvoxflow-example-plugin.so`.
add_library(voxflow_example_plugin MODULE invert_plugin/image_invert.cpp invert_plugin/plugin.cpp)
set_target_properties(voxflow_example_plugin PROPERTIES OUTPUT_NAME voxflow-example-plugin PREFIX lib)
target_include_directories(voxflow_example_plugin PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(voxflow_example_plugin PRIVATE voxflow::core)
