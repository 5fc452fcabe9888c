# bake/aa: number types (Interval, Affine), rounding, approximations of non-affine functions.
# std only. Contraction off (project_options) so each operation is rounded once.
# The bounds assume IEEE arithmetic with every operation rounded once (fp_environment.hpp): refuse
# flags that void that before anything is built.
foreach(flags_var CMAKE_CXX_FLAGS CMAKE_CXX_FLAGS_${CMAKE_BUILD_TYPE})
  string(TOUPPER "${flags_var}" flags_var)
  if("${${flags_var}}" MATCHES "-ffast-math|-Ofast|-ffp-contract=fast|-ffp-contract=on|-funsafe-math-optimizations|-fassociative-math|-freciprocal-math|-ffinite-math-only")
    message(FATAL_ERROR "bake/aa: ${flags_var} (${${flags_var}}) contains a flag that voids the rigorous bounds "
                        "(fast math, contraction or reassociation); see bake/aa/fp_environment.hpp")
  endif()
endforeach()

add_library(bake_aa STATIC
  fp_environment.cpp
  interval_elementary.cpp
  taylor_model.cpp  # Taylor models over boxes, turned into affine forms (noise, normalize, Bezier blocks)
  affine.cpp
  affine_elementary.cpp
  provenance.cpp)
target_include_directories(bake_aa PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_features(bake_aa PUBLIC cxx_std_20)
target_link_libraries(bake_aa PRIVATE project_options)
# Copies of a few terms stay inline loops (GCC would turn them into memcpy calls).
target_compile_options(bake_aa PRIVATE -fno-tree-loop-distribute-patterns)
# -ffp-contract=off must also hold in every includer's copy of the inline interval arithmetic.
target_compile_options(bake_aa PUBLIC -ffp-contract=off -fno-fast-math)

add_subdirectory(tools)
