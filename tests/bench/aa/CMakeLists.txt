# Micro-benchmark of the number types (run on demand: build/release/tests/bench/aa/aa_bench).
add_executable(aa_bench aa_bench.cpp)
target_link_libraries(aa_bench PRIVATE bake_aa Boost::boost project_options)
