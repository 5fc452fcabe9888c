shadebake_test(sample_test
  SOURCES sampler_test.cpp domain_test.cpp
  LIBS bake_sample)
shadebake_test(sample_aa_test
  SOURCES aa_sampler_test.cpp
  LIBS bake_sample bake_aa mpfr_reference)
