shadebake_test(shading_noise_test SOURCES noise_test.cpp LIBS shading mpfr_reference)
shadebake_test(shading_builtins_test SOURCES builtins_test.cpp LIBS shading mpfr_reference)
