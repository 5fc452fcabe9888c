# `bake auto`: which products a material needs, the resolution cap, the command's
# statistics. Needs area sampling (the proof evaluates shaders in affine arithmetic).
shadebake_test(auto_test
  SOURCES analysis_test.cpp resolution_test.cpp command_test.cpp fanout_test.cpp
  LIBS bake_lib)
add_dependencies(auto_test bake)
if(SHADEBAKE_SANITIZE)
  target_compile_definitions(auto_test PRIVATE SHADEBAKE_SANITIZE)  # smaller products (command_test.cpp)
endif()
