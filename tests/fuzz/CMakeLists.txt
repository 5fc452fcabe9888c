# Fuzzing (issue 7). The libFuzzer targets are built and run by scripts/fuzz.sh (clang, a project
# of their own in standalone/). Here, in the main build and the default test run: every input the
# fuzzers found a problem with (regressions/<target>/) and every seed (seeds/<target>/) replayed
# through the same loader entry points (fuzz_entries.cpp), plain GoogleTest, no fuzzer.
if(TARGET surface AND TARGET bake_io AND TARGET render_scene)
  shadebake_test(fuzz_regressions_test
    SOURCES replay_test.cpp fuzz_entries.cpp
    LIBS surface bake_io render_scene TinyGLTF::TinyGLTF)
  target_include_directories(fuzz_regressions_test PRIVATE ${CMAKE_SOURCE_DIR}/bake ${CMAKE_SOURCE_DIR})
  target_compile_definitions(fuzz_regressions_test PRIVATE
    SHADEBAKE_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  # The light-field container (bake/lightfield, lightfield branch): replayed once it is merged.
  if(TARGET bake_lightfield_format)
    target_sources(fuzz_regressions_test PRIVATE lightfield_entry.cpp)
    target_link_libraries(fuzz_regressions_test PRIVATE bake_lightfield_format)
    target_compile_definitions(fuzz_regressions_test PRIVATE SHADEBAKE_FUZZ_LIGHTFIELD=1)
  endif()
endif()
