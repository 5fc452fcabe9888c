# Benchmarks of the SVBRDF product (run on demand, never under ctest).
add_executable(svbrdf_fit_bench fit_bench.cpp)
target_link_libraries(svbrdf_fit_bench PRIVATE bake_svbrdf project_options)
add_executable(svbrdf_fit_map_bench fit_map_bench.cpp)
target_link_libraries(svbrdf_fit_map_bench PRIVATE bake_svbrdf bake_io project_options)
add_executable(svbrdf_grazing_bench grazing_bench.cpp)
target_link_libraries(svbrdf_grazing_bench PRIVATE bake_svbrdf project_options)

# BRDF mode against baked-texture mode at 1280x720 (needs bake + viewer).
#   cmake --build build/release --target svbrdf_frame_time_bench && build/release/tests/bench/svbrdf/svbrdf_frame_time_bench
if(TARGET render AND TARGET bake)
  add_executable(svbrdf_frame_time_bench frame_time_bench.cpp)
  target_link_libraries(svbrdf_frame_time_bench PRIVATE render_test_support project_options)
  target_compile_definitions(svbrdf_frame_time_bench PRIVATE
    SHADEBAKE_BINARY_DIR="${CMAKE_BINARY_DIR}" BAKE_EXECUTABLE="$<TARGET_FILE:bake>")
  add_dependencies(svbrdf_frame_time_bench viewer bake)
endif()

# The validation error of baked maps on an independent dense direction set (bake/svbrdf/README.md).
add_executable(svbrdf_validation_bench validation_bench.cpp)
target_link_libraries(svbrdf_validation_bench PRIVATE bake_svbrdf bake_scene project_options)
