# Tests of the bake command and its glue (need the shaders and surfaces).
shadebake_test(bake_cli_test
  SOURCES cli_test.cpp coverage_test.cpp output_set_test.cpp
  LIBS bake_lib TinyGLTF::TinyGLTF)
add_dependencies(bake_cli_test bake)
# Area sampling with real shaders: the guarantee (with MPFR) and wood's widths.
shadebake_test(bake_area_test
  SOURCES containment_test.cpp area_bake_test.cpp
  LIBS bake_lib mpfr_reference)
# The guarantee on each texel's box-filtered value over its chart area (32^2; 128^2 in stress).
shadebake_test(bake_mean_containment_test SOURCES mean_containment_test.cpp LIBS bake_lib)
if(SHADEBAKE_SANITIZE)
  target_compile_definitions(bake_mean_containment_test PRIVATE SHADEBAKE_SANITIZE)  # a smaller budget
endif()
shadebake_test(bake_mean_containment_stress SOURCES mean_containment_test.cpp LIBS bake_lib
  LABELS stress TIMEOUT 3600)
target_compile_definitions(bake_mean_containment_stress PRIVATE MEAN_CONTAINMENT_RES=128)
