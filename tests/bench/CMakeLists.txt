# Benchmarks: executables run on demand (never ctest tests). Each area keeps its own subfolder.
foreach(sub aa bake render lightfield svbrdf evidence)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
