# Light fields: the container and the slab lookup (bake_lightfield_format, light enough for the
# viewer to link: GLM, nlohmann_json, Imath half, zlib), and the ray casting and resampling that
# fill slabs (bake_lightfield).
find_package(Imath CONFIG REQUIRED)  # half floats (comes with libopenimageio-dev)
find_package(ZLIB REQUIRED)          # CRC-32 of the container's blob
# BC1/BC3 block compression (libsquish-dev; its pkg-config file names a wrong include folder).
find_path(SQUISH_INCLUDE_DIR squish.h REQUIRED)
find_library(SQUISH_LIBRARY squish REQUIRED)

add_library(bake_lightfield_format STATIC
  slab_geometry.cpp
  container.cpp
  block_compression.cpp
  quadrilinear.cpp)
# Included as "lightfield/...", like the other bake modules (include root bake/).
target_include_directories(bake_lightfield_format PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(bake_lightfield_format
  PUBLIC glm::glm nlohmann_json::nlohmann_json
  PRIVATE Imath::Imath ZLIB::ZLIB ${SQUISH_LIBRARY} project_options)
target_include_directories(bake_lightfield_format PRIVATE ${SQUISH_INCLUDE_DIR})

add_library(bake_lightfield STATIC
  triangle_mesh.cpp
  bvh.cpp
  resample.cpp
  compress_lightfield.cpp)
target_link_libraries(bake_lightfield
  PUBLIC bake_lightfield_format surface
  PRIVATE TBB::tbb project_options)

# The hierarchical acquisition over (s, t) x view direction with the shaders and the adaptive
# sampler, and the whole product (bake_lightfield_acquisition).
add_library(bake_lightfield_acquisition STATIC
  view_directions.cpp
  leaf_store.cpp
  shading_scene.cpp
  acquisition.cpp
  lightfield_bake.cpp)
target_link_libraries(bake_lightfield_acquisition
  PUBLIC bake_lightfield bake_sample bake_aa shaders surface shading
  PRIVATE TBB::tbb project_options)
