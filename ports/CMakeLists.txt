# Port kinds for the data types (volume, volume sequence, image): aliases of
# the generic DataInport/DataOutport plus each type's name and editor colour.
add_library(voxflow_ports INTERFACE)
add_library(voxflow::ports ALIAS voxflow_ports)
target_include_directories(voxflow_ports INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(voxflow_ports INTERFACE voxflow::core)
