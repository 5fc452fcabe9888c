# bake_svbrdf: the space-variant BRDF product (issue 6): the Ward/GMD model, the per-texel fit,
# direction sampling and acquisition bookkeeping, parameter maps and their glTF approximation.
add_library(bake_svbrdf STATIC
  ward.cpp
  frame.cpp
  sample.cpp
  fit.cpp
  directions.cpp
  acquisition.cpp
  atomic_files.cpp
  maps.cpp
  gltf_material.cpp
  material_texel.cpp)
target_include_directories(bake_svbrdf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(bake_svbrdf
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json shaders surface
  PRIVATE PkgConfig::OIIO project_options)
