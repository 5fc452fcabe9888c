# Fuzzing. The libFuzzer targets are built and run by scripts/fuzz.sh (clang, a project of their
# own in standalone/). Here, in the main build and the default test run: every input the fuzzers
# found a problem with (regressions/<format>/) and every seed (seeds/<format>/) replayed through
# the same loader entry points (fuzz_entries.cpp), plain GoogleTest, no fuzzer.
if(TARGET render_scene)  # the viewer's readers are replayed too
  shadebake_test(fuzz_regressions_test
    SOURCES replay_test.cpp fuzz_entries.cpp lightfield_entry.cpp
    LIBS surface bake_io render_scene bake_lightfield_format TinyGLTF::TinyGLTF PkgConfig::OIIO)
  target_include_directories(fuzz_regressions_test PRIVATE ${CMAKE_SOURCE_DIR}/bake ${CMAKE_SOURCE_DIR})
  target_compile_definitions(fuzz_regressions_test PRIVATE
    SHADEBAKE_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()
