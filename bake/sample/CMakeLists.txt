# bake_sample: the adaptive area sampler (n-dimensional regions, split by provenance), per-texel
# reconstruction, point sampling on the same path, and the texture product.
add_library(bake_sample STATIC
  adaptive_sampler.cpp
  coverage.cpp
  domain.cpp
  point_sampling.cpp
  reconstruct.cpp
  texture_bake.cpp)
target_include_directories(bake_sample PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# aa_forms.hpp (header only) turns aa's Interval and Affine into area samples.
target_link_libraries(bake_sample PUBLIC TBB::tbb bake_aa PRIVATE project_options)
