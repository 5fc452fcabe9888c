# Benchmarks: executables run on demand (never ctest tests). Each area keeps its own subfolder.
foreach(sub aa bake render lightfield svbrdf evidence)
  add_subdirectory(${sub})
endforeach()
