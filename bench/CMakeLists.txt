# Benchmarks: built with the project, never run as tests (see docs/performance.md).
add_executable(bench_raycaster raycaster_bench.cpp)
target_link_libraries(bench_raycaster PRIVATE voxflow::processors voxflow::ports)
add_executable(bench_geometry geometry_bench.cpp)
target_link_libraries(bench_geometry PRIVATE voxflow::processors voxflow::ports)

# The C++ half of bench/python_render_bench.py (render into numpy vs the CLI path).
add_executable(bench_render_path render_path_bench.cpp)
target_link_libraries(bench_render_path PRIVATE voxflow::processors voxflow::ports)
# The cheap paths next to a frame (cross-hair move, time-step switch, no-op evaluation).
add_executable(bench_cheap_paths cheap_paths_bench.cpp)
target_link_libraries(bench_cheap_paths PRIVATE voxflow::processors voxflow::ports)

# The readers against a plain read of the same bytes, in one process.
add_executable(bench_reader_load reader_load_bench.cpp)
target_link_libraries(bench_reader_load PRIVATE voxflow::processors)
# The DICOM half of bench/reader_peers.sh (series written with GDCM, a bare
# gdcm::ImageReader loop as the peer of compressed decoding).
find_package(GDCM REQUIRED)
add_executable(bench_dicom_peer dicom_peer_bench.cpp)
target_include_directories(bench_dicom_peer PRIVATE ${GDCM_INCLUDE_DIRS})
target_link_libraries(bench_dicom_peer PRIVATE voxflow::processors gdcmMSFF)

# The VTK peer (bench/vtk_peer_bench.cpp): opt-in, so that the default build
# and CI never look for VTK (scripts/bench.sh installs libvtk9-dev and turns
# it on). Debian's VTK package config needs MPI found first.
option(VOXFLOW_BUILD_VTK_PEER "Build bench_vtk_peer (needs VTK 9: libvtk9-dev)" OFF)
if(VOXFLOW_BUILD_VTK_PEER)
  find_package(MPI QUIET)
  find_package(VTK 9 COMPONENTS CommonCore CommonDataModel RenderingCore RenderingOpenGL2
               RenderingVolume RenderingVolumeOpenGL2)
  if(VTK_FOUND)
    add_executable(bench_vtk_peer vtk_peer_bench.cpp)
    # voxflow::core only (phantom, transfer function, PNG): no voxflow GL in the VTK process.
    target_link_libraries(bench_vtk_peer PRIVATE voxflow::core ${VTK_LIBRARIES})
    # Registers the OpenGL2 overrides, so vtkGPUVolumeRayCastMapper::New() is the real mapper.
    vtk_module_autoinit(TARGETS bench_vtk_peer MODULES ${VTK_LIBRARIES})
  else()
    message(WARNING "VOXFLOW_BUILD_VTK_PEER is on but VTK 9 was not found (apt-get install libvtk9-dev): no bench_vtk_peer")
  endif()
endif()

# Four channels (MultiChannelRayCaster) against one (RayCaster), same volume size and picture.
add_executable(bench_multichannel bench_multichannel.cpp)
target_link_libraries(bench_multichannel PRIVATE voxflow::processors voxflow::ports)
# A segmentation's rendering against the intensity DVR, all labels' surfaces against one.
add_executable(bench_labels bench_labels.cpp)
target_link_libraries(bench_labels PRIVATE voxflow::processors voxflow::ports)
