shadebake_test(sample_test
  SOURCES sampler_test.cpp domain_test.cpp
  LIBS bake_sample)
