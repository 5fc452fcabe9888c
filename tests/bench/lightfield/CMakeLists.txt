# Light-field benchmarks (run on demand): ray casting and resampling throughput.
add_executable(lightfield_bench bench_lightfield.cpp)
target_link_libraries(lightfield_bench PRIVATE lightfield_test_meshes bake_lightfield TBB::tbb project_options)
