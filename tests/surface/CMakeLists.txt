shadebake_test(surface_test SOURCES surface_test.cpp LIBS shaders surface mpfr_reference)
shadebake_test(surface_gltf_test SOURCES gltf_test.cpp LIBS shaders surface mpfr_reference)
