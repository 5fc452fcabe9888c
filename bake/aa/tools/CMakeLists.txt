# aa_demo: a table of bounds for a few expressions over a box, affine beside interval arithmetic.
add_executable(aa_demo aa_demo.cpp)
target_link_libraries(aa_demo PRIVATE bake_aa project_options)
