# aa_demo: a table of bounds for a few expressions over a box, affine beside interval arithmetic.
add_executable(aa_demo aa_demo.cpp)
target_link_libraries(aa_demo PRIVATE bake_aa project_options)

# Contraction has no compiler macro: this tool asks the library's own compiled code whether it
# fuses a * b + c, and fails the build right after linking if it does (fp_environment.hpp).
add_executable(aa_fp_check aa_fp_check.cpp)
target_link_libraries(aa_fp_check PRIVATE bake_aa project_options)
add_custom_command(TARGET aa_fp_check POST_BUILD COMMAND aa_fp_check
                   COMMENT "Checking that bake/aa is compiled without floating-point contraction")
