# Tests run under ctest (GoogleTest). Labels: none = default run; "stress" = long runs on demand
# (ctest --preset stress); benchmarks under bench/ are executables, never tests.

# An XDG runtime folder for the Vulkan loader and WSI (they complain without one).
set(SHADEBAKE_TEST_RUNTIME_DIR "${CMAKE_BINARY_DIR}/xdg-runtime")
file(MAKE_DIRECTORY "${SHADEBAKE_TEST_RUNTIME_DIR}")
file(CHMOD "${SHADEBAKE_TEST_RUNTIME_DIR}" DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)

# shadebake_test(<name> SOURCES ... [LIBS ...] [LABELS ...] [TIMEOUT s])
# One GoogleTest executable; each TEST() becomes a ctest test carrying the labels. Each test case
# writes only into its own folder, <build>/test-output/<name>.<Suite>.<Test> (support/test_folder.hpp):
# ctest runs them in parallel, in any order.
function(shadebake_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} test_folder GTest::gtest GTest::gtest_main project_options)
  target_compile_definitions(${name} PRIVATE
    SHADEBAKE_SHARED_DIR="${SHADEBAKE_SHARED_DIR}"
    SHADEBAKE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    SHADEBAKE_BINARY_DIR="${CMAKE_BINARY_DIR}")
  # Test names are prefixed with the executable's name, so two executables may reuse TEST names.
  set(props TIMEOUT ${T_TIMEOUT} ENVIRONMENT "XDG_RUNTIME_DIR=${SHADEBAKE_TEST_RUNTIME_DIR}")
  if(T_LABELS)
    list(APPEND props LABELS "${T_LABELS}")
  endif()
  gtest_discover_tests(${name}
    TEST_PREFIX "${name}."
    DISCOVERY_MODE PRE_TEST
    PROPERTIES ${props})
endfunction()

if(TARGET render)
  add_subdirectory(render_hooks)
endif()
foreach(sub layout support aa shading shaders surface io sample bake lightfield svbrdf render app auto stress fuzz bench)
  add_subdirectory(${sub})
endforeach()
