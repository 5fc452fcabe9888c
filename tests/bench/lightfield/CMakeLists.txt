# Light-field benchmarks (run on demand): ray casting and resampling throughput.
add_executable(lightfield_bench bench_lightfield.cpp)
target_link_libraries(lightfield_bench PRIVATE lightfield_test_meshes bake_lightfield TBB::tbb project_options)

# Acquisition (hierarchical against brute force, two shaders) and frame time
# (light-field mode against baked-texture mode at 1280x720). Run on demand:
#   cmake --build build/release --target lightfield_acquisition_bench bake viewer
#   build/release/tests/bench/lightfield/lightfield_acquisition_bench
if(TARGET lightfield_test_scene AND TARGET render_test_support AND TARGET bake)
  add_executable(lightfield_acquisition_bench bench_acquisition_frame.cpp)
  target_include_directories(lightfield_acquisition_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests/lightfield)
  target_link_libraries(lightfield_acquisition_bench PRIVATE lightfield_test_scene render_test_support project_options)
  target_compile_definitions(lightfield_acquisition_bench PRIVATE
    SHADEBAKE_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SHADEBAKE_BINARY_DIR="${CMAKE_BINARY_DIR}"
    BAKE_EXECUTABLE="$<TARGET_FILE:bake>")
  add_dependencies(lightfield_acquisition_bench viewer bake)
endif()
