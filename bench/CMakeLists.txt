# Benchmarks: built with the project, never run as tests (see docs/performance.md).
add_executable(bench_raycaster raycaster_bench.cpp)
target_link_libraries(bench_raycaster PRIVATE voxflow::processors voxflow::ports)
add_executable(bench_geometry geometry_bench.cpp)
target_link_libraries(bench_geometry PRIVATE voxflow::processors voxflow::ports)
