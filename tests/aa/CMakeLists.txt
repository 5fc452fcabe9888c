# Tests of bake/aa: unit tests, containment against MPFR, expression trees, ITF1788 vectors,
# numerical stability. The *_stress variants run 100x more trials under the "stress" label.
shadebake_test(aa_unit_test SOURCES unit_test.cpp LIBS bake_aa mpfr_reference)
