# Light-field tests: slab geometry, container, BVH, lookup, resampling. Each runs in well under a
# second or two in release.
find_package(ZLIB REQUIRED)          # the container test recomputes CRCs of edited files
find_package(Imath CONFIG REQUIRED)  # and reads half floats

add_library(lightfield_test_meshes STATIC test_meshes.cpp)
target_link_libraries(lightfield_test_meshes PUBLIC bake_lightfield TinyGLTF::TinyGLTF PRIVATE bake_gltf_checks project_options)

shadebake_test(lightfield_geometry_test SOURCES test_slab_geometry.cpp LIBS bake_lightfield_format LABELS lightfield)
shadebake_test(lightfield_container_test SOURCES test_container.cpp LIBS bake_lightfield_format ZLIB::ZLIB Imath::Imath LABELS lightfield)
shadebake_test(lightfield_block_compression_test SOURCES test_block_compression.cpp LIBS bake_lightfield LABELS lightfield)
shadebake_test(lightfield_bvh_test SOURCES test_bvh.cpp LIBS lightfield_test_meshes LABELS lightfield)
shadebake_test(lightfield_lookup_test SOURCES test_quadrilinear.cpp LIBS bake_lightfield_format LABELS lightfield)
shadebake_test(lightfield_resample_test SOURCES test_resample.cpp LIBS lightfield_test_meshes TBB::tbb LABELS lightfield)

# The acquisition and the product.
add_library(lightfield_test_scene STATIC lightfield_test_scene.cpp)
target_link_libraries(lightfield_test_scene PUBLIC bake_lightfield_acquisition PRIVATE project_options)
shadebake_test(lightfield_acquisition_test SOURCES test_acquisition.cpp LIBS lightfield_test_scene LABELS lightfield)

# The GLSL lookup on lavapipe against the CPU lookup (needs the renderer).
if(TARGET render)
  shadebake_test(lightfield_gpu_lookup_test SOURCES test_gpu_lookup.cpp LIBS render_test_hooks lightfield_test_meshes LABELS lightfield)
endif()

# `bake lightfield` of the demo teapot, drawn by the viewer's light-field mode headless,
# against a CPU reference that shades every pixel's ray directly (needs the bake command, the
# viewer and the image-test support of tests/render).
if(TARGET render AND TARGET bake)
  shadebake_test(lightfield_image_test SOURCES test_lightfield_image.cpp
    LIBS render_test_support bake_lib bake_lightfield_acquisition LABELS lightfield)
  # The same at 1280 x 720 (a few minutes): on demand.
  shadebake_test(lightfield_image_stress_test SOURCES test_lightfield_image.cpp
    LIBS render_test_support bake_lib bake_lightfield_acquisition LABELS stress TIMEOUT 1800)
  target_compile_definitions(lightfield_image_stress_test PRIVATE SHADEBAKE_LIGHTFIELD_FULL_VIEWPORT)
  foreach(t lightfield_image_test lightfield_image_stress_test)
    target_compile_definitions(${t} PRIVATE BAKE_EXECUTABLE="$<TARGET_FILE:bake>")
    add_dependencies(${t} viewer bake)
    if(SHADEBAKE_SANITIZE)
      target_compile_definitions(${t} PRIVATE SHADEBAKE_SANITIZE)  # smaller sizes
    endif()
  endforeach()
endif()

# Texture mode against the procedural shader itself: `bake auto` of the demo's marble teapot and wood
# sphere (textures only), the viewer's texture mode headless, against the same direct per-ray
# shading as the light-field image test.
if(TARGET render AND TARGET bake)
  shadebake_test(texture_image_test SOURCES test_texture_image.cpp
    LIBS render_test_support bake_lib bake_lightfield_acquisition)
  target_compile_definitions(texture_image_test PRIVATE BAKE_EXECUTABLE="$<TARGET_FILE:bake>")
  add_dependencies(texture_image_test viewer bake)
  if(SHADEBAKE_SANITIZE)
    target_compile_definitions(texture_image_test PRIVATE SHADEBAKE_SANITIZE)
  endif()
endif()
