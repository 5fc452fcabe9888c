# Tests of bake/aa: unit tests, containment against MPFR, expression trees, ITF1788 vectors,
# numerical stability. The *_stress variants run 100x more trials under the "stress" label.
shadebake_test(aa_unit_test SOURCES unit_test.cpp LIBS bake_aa mpfr_reference)

shadebake_test(aa_containment_test SOURCES containment_test.cpp LIBS bake_aa mpfr_reference)
shadebake_test(aa_containment_stress SOURCES containment_test.cpp LIBS bake_aa mpfr_reference LABELS stress TIMEOUT 3000)
target_compile_definitions(aa_containment_stress PRIVATE AA_TRIAL_SCALE=100)
