# Tests of bake/aa: unit tests, containment against MPFR, expression trees, ITF1788 vectors,
# numerical stability. The *_stress variants run 100x more trials under the "stress" label.
shadebake_test(aa_unit_test SOURCES unit_test.cpp LIBS bake_aa mpfr_reference)

shadebake_test(aa_containment_test SOURCES containment_test.cpp LIBS bake_aa mpfr_reference)
shadebake_test(aa_containment_stress SOURCES containment_test.cpp LIBS bake_aa mpfr_reference LABELS stress TIMEOUT 3000)
target_compile_definitions(aa_containment_stress PRIVATE AA_TRIAL_SCALE=100)

shadebake_test(aa_expression_tree_test SOURCES expression_tree_test.cpp LIBS bake_aa mpfr_reference)
shadebake_test(aa_expression_tree_stress SOURCES expression_tree_test.cpp LIBS bake_aa mpfr_reference LABELS stress TIMEOUT 3000)
target_compile_definitions(aa_expression_tree_stress PRIVATE AA_TRIAL_SCALE=100)

# ITF1788 vectors: a reader/runner library, the runner executable (any .itl file) and the ctest test
# over the two files in shared/itf1788.
add_library(aa_itl STATIC itl.cpp)
target_link_libraries(aa_itl PUBLIC bake_aa mpfr_reference PRIVATE project_options)
add_executable(aa_itl_runner itl_runner.cpp)
target_link_libraries(aa_itl_runner PRIVATE aa_itl project_options)
shadebake_test(aa_itf1788_test SOURCES itf1788_test.cpp LIBS aa_itl)

shadebake_test(aa_stability_test SOURCES stability_test.cpp LIBS bake_aa mpfr_reference)
shadebake_test(aa_stability_stress SOURCES stability_test.cpp LIBS bake_aa mpfr_reference LABELS stress TIMEOUT 3000)
target_compile_definitions(aa_stability_stress PRIVATE AA_TRIAL_SCALE=100)

# Full forms with disjoint derived symbols through sum_of_products, linear_form and the binary
# operations at K = 8, 16, 24, 32 (buffer bounds; also under the ASan/UBSan preset).
shadebake_test(aa_full_forms_test SOURCES full_forms_test.cpp LIBS bake_aa mpfr_reference)
shadebake_test(aa_full_forms_stress SOURCES full_forms_test.cpp LIBS bake_aa mpfr_reference LABELS stress TIMEOUT 3000)
target_compile_definitions(aa_full_forms_stress PRIVATE AA_TRIAL_SCALE=100)

# The floating-point guards fail where they should: -ffast-math and friends do not compile, and
# the contraction check detects -ffp-contract=fast (fp_environment.hpp). It works in a folder of its
# own, named after the test like those of the gtest cases (support/test_folder.hpp).
add_test(NAME aa_fp_guard_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fp_guard_test.sh ${CMAKE_CXX_COMPILER} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/test-output/aa_fp_guard_test)
