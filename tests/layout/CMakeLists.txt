# The tree's layout rules. The include boundaries (cmake/CheckIncludeBoundaries.cmake) on the
# source tree, and on a small fixture tree that breaks each rule once, so that the check is seen
# to fail when it should.
set(check ${PROJECT_SOURCE_DIR}/cmake/CheckIncludeBoundaries.cmake)
add_test(NAME layout.include_boundaries
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${check})
add_test(NAME layout.include_boundaries_catch_violations
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/fixture -P ${check})
# Passes only when the check fails with exactly the fixture's three violations named.
set_tests_properties(layout.include_boundaries_catch_violations PROPERTIES
  PASS_REGULAR_EXPRESSION "render/uses_aa.hpp:2:.*app/uses_shading.cpp:3:.*bake/uses_vulkan.cpp:4:.*3 include boundary violations")

# One formatting across the tree: every tracked C++ source is as .clang-format formats it
# (scripts/format.sh --check names the files that are not; `bash scripts/format.sh` fixes them).
add_test(NAME layout.formatting COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/format.sh --check)
