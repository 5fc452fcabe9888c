# Frame time of the viewer at 1280x720 (headless and windowed under xvfb-run). Run on demand:
#   cmake --build build/release --target bench_render_frame_time && build/release/tests/bench/render/bench_render_frame_time
add_executable(bench_render_frame_time frame_time.cpp)
target_link_libraries(bench_render_frame_time PRIVATE render_test_support render_scene project_options)
target_compile_definitions(bench_render_frame_time PRIVATE
  SHADEBAKE_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SHADEBAKE_BINARY_DIR="${CMAKE_BINARY_DIR}"
  SHADEBAKE_SHARED_DIR="${SHADEBAKE_SHARED_DIR}")
add_dependencies(bench_render_frame_time viewer)
