# Tests of the bake command and its glue (need the shaders and surfaces).
if(TARGET bake_lib)
  shadebake_test(bake_cli_test
    SOURCES cli_test.cpp coverage_test.cpp
    LIBS bake_lib TinyGLTF::TinyGLTF)
  add_dependencies(bake_cli_test bake)
endif()
