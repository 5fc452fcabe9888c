# Test support shared by every test executable: one writable folder per test case
# (test_folder.hpp), linked into each by shadebake_test().
add_library(test_folder STATIC test_folder.cpp)
target_include_directories(test_folder PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_folder PUBLIC GTest::gtest PRIVATE project_options)
target_compile_definitions(test_folder PRIVATE SHADEBAKE_BINARY_DIR="${CMAKE_BINARY_DIR}")

# The rule can fail: two cases, two folders, each empty on entry; none outside a case.
shadebake_test(test_folder_test SOURCES test_folder_test.cpp)
