# Broken plugins for the loader's error paths.
add_library(voxflow_bad_abi_plugin MODULE bad_abi_plugin.cpp)
set_target_properties(voxflow_bad_abi_plugin PROPERTIES OUTPUT_NAME voxflow-bad-abi-plugin PREFIX lib)
target_link_libraries(voxflow_bad_abi_plugin PRIVATE voxflow::framework)
add_library(voxflow_no_entry_plugin MODULE no_entry_plugin.cpp)
set_target_properties(voxflow_no_entry_plugin PROPERTIES OUTPUT_NAME voxflow-no-entry-plugin PREFIX lib)
