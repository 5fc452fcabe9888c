# Benchmarks of the SVBRDF product (run on demand, never under ctest).
add_executable(svbrdf_fit_bench fit_bench.cpp)
target_link_libraries(svbrdf_fit_bench PRIVATE bake_svbrdf project_options)
add_executable(svbrdf_fit_map_bench fit_map_bench.cpp)
target_link_libraries(svbrdf_fit_map_bench PRIVATE bake_svbrdf bake_io project_options)
add_executable(svbrdf_grazing_bench grazing_bench.cpp)
target_link_libraries(svbrdf_grazing_bench PRIVATE bake_svbrdf project_options)
