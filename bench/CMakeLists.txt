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
