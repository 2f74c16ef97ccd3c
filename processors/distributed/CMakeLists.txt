# Sort-last compositing over MPI (docs/scale.md), built where Open MPI is
# found (processors/CMakeLists.txt); the compositing itself is the engine's
# (framework/voxflow/sortlast/), which needs no MPI.
add_library(voxflow_distributed STATIC mpi_compositor.cpp)
target_include_directories(voxflow_distributed PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(voxflow_distributed PUBLIC voxflow::core MPI::MPI_CXX)

add_executable(sortlast_mpi_check tests/sortlast_mpi_check.cpp)
target_link_libraries(sortlast_mpi_check PRIVATE voxflow_distributed)
target_include_directories(sortlast_mpi_check PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # sortlast_test_layers.h
# Its test (mpi.sortlast_compositing) is registered in tests/CMakeLists.txt.
