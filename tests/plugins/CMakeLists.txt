# Plugins for the loader's paths: broken ones for its error paths (each one
# way a plugin can be bad), and a working one that links the core library
# only (the GL-free proof: tests/unit/test_core_plugin.cpp, test_core_links.cpp).
function(voxflow_test_plugin target file)
  add_library(${target} MODULE ${file})
  string(REPLACE "_" "-" name ${target})
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${name} PREFIX lib)
  target_link_libraries(${target} PRIVATE voxflow::core)
endfunction()

voxflow_test_plugin(voxflow_bad_abi_plugin bad_abi_plugin.cpp)
voxflow_test_plugin(voxflow_bad_compiler_plugin bad_compiler_plugin.cpp)
voxflow_test_plugin(voxflow_previous_abi_plugin previous_abi_plugin.cpp)
voxflow_test_plugin(voxflow_throwing_plugin throwing_plugin.cpp)
voxflow_test_plugin(voxflow_throwing_non_std_plugin throwing_plugin.cpp)
target_compile_definitions(voxflow_throwing_non_std_plugin PRIVATE VOXFLOW_THROW_NON_STD)
voxflow_test_plugin(voxflow_conflicting_plugin conflicting_plugin.cpp)
voxflow_test_plugin(voxflow_volume_threshold_plugin volume_threshold_plugin.cpp)
voxflow_test_plugin(voxflow_null_factory_plugin null_factory_plugin.cpp)
# No entry point, and linked to nothing of Voxflow.
add_library(voxflow_no_entry_plugin MODULE no_entry_plugin.cpp)
set_target_properties(voxflow_no_entry_plugin PROPERTIES OUTPUT_NAME voxflow-no-entry-plugin PREFIX lib)

set(VOXFLOW_TEST_PLUGINS voxflow_example_plugin voxflow_bad_abi_plugin voxflow_bad_compiler_plugin voxflow_previous_abi_plugin
    voxflow_throwing_plugin voxflow_throwing_non_std_plugin voxflow_conflicting_plugin
    voxflow_volume_threshold_plugin voxflow_null_factory_plugin voxflow_no_entry_plugin PARENT_SCOPE)
