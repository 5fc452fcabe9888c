# bake_svbrdf: the space-variant BRDF product: the Ward/GMD model, the per-texel fit,
# direction sampling and acquisition bookkeeping, parameter maps and their glTF approximation.
add_library(bake_svbrdf STATIC
  brdf_params.cpp
  frame.cpp
  sample.cpp
  fit.cpp
  fit_support.cpp
  fit_renderman.cpp
  directions.cpp
  acquisition.cpp
  maps.cpp
  gltf_material.cpp
  material_texel.cpp
  fit_weights.cpp
  map_fit.cpp
  gltf_copy.cpp)
target_include_directories(bake_svbrdf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(bake_svbrdf
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json shaders surface bake_sample bake_io
  PRIVATE project_options)
# The fit is Eigen expression templates and AutoDiffScalar: unoptimised they run about 500 times
# slower, which makes the sanitizer (debug) test run take many minutes. -O1 keeps ASan and UBSan
# fully active and the debug run in seconds.
target_compile_options(bake_svbrdf PRIVATE $<$<CONFIG:Debug>:-O1>)
