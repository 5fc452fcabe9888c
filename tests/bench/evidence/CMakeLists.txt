# Evidence benchmarks: run time against error, scaling, symbol budget. Run on demand:
#   build/release/tests/bench/evidence/bench_evidence --help
add_executable(bench_evidence bench_evidence.cpp)
target_link_libraries(bench_evidence PRIVATE bake_lib project_options)
target_compile_definitions(bench_evidence PRIVATE SHADEBAKE_EVIDENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
