# Bake benchmarks (run on demand, never ctest tests): the paper's Table 1, its figures 2 and 3,
# and the teapot bake time. Need area sampling (aa and the shaders built over it).
foreach(b table1 wood_figures teapot texel_rest noise_width)
  add_executable(bench_bake_${b} bench_${b}.cpp)
  target_link_libraries(bench_bake_${b} PRIVATE bake_lib project_options)
endforeach()
set_target_properties(bench_bake_wood_figures PROPERTIES OUTPUT_NAME bench_bake_wood)
