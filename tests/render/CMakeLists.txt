# Renderer tests. render_reference_test: CPU only (camera, reference renderer, loader facts).
# render_image_test: the viewer executable on lavapipe against the CPU references.
# render_vulkan_test: the renderer library under the validation layer.
add_library(render_test_support STATIC
  cpu_reference.cpp
  cpu_raster.cpp
  reference_gltf.cpp
  image_compare.cpp
  flip.cpp
  test_scenes.cpp
  viewer_process.cpp
  viewer_checks.cpp)
target_include_directories(render_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(render_test_support
  PUBLIC render_scene nlohmann_json::nlohmann_json GTest::gtest test_folder
  PRIVATE TinyGLTF::TinyGLTF PkgConfig::OIIO project_options)
target_compile_definitions(render_test_support PRIVATE
  VIEWER_EXECUTABLE="$<TARGET_FILE:viewer>")
# Tests use VIEWER_EXECUTABLE too (tests/app runs it under xvfb-run).
target_compile_definitions(render_test_support INTERFACE VIEWER_EXECUTABLE="$<TARGET_FILE:viewer>")

shadebake_test(render_reference_test
  SOURCES camera_test.cpp reference_test.cpp image_compare_test.cpp flip_test.cpp gltf_model_test.cpp view_scene_test.cpp
  LIBS render_test_support render_scene)

# The loader confined to the model's folder (cases shared with bake's reader).
shadebake_test(render_gltf_confinement_test
  SOURCES gltf_confinement_test.cpp
  LIBS render_scene)

shadebake_test(render_image_test
  SOURCES textured_image_test.cpp translucency_test.cpp silhouette_test.cpp malformed_input_test.cpp
  LIBS render_test_support render_scene)
add_dependencies(render_image_test viewer)

shadebake_test(render_vulkan_test
  SOURCES validation_test.cpp frame_paths_test.cpp svbrdf_lights_test.cpp
  LIBS render render_test_hooks render_test_support glsl)

# The interfaces the C++ and the GLSL share (push constants, uniform blocks, array sizes), read
# back from the compiled SPIR-V.
shadebake_test(render_shader_interface_test
  SOURCES shader_interface_test.cpp spirv_blocks.cpp
  LIBS glsl glm::glm)

# The demo teapot through the real bake (needs the `bake` command).
if(TARGET bake)
  shadebake_test(render_teapot_test
    SOURCES teapot_test.cpp
    LIBS render_test_support render_scene)
  target_compile_definitions(render_teapot_test PRIVATE BAKE_EXECUTABLE="$<TARGET_FILE:bake>")
  add_dependencies(render_teapot_test viewer bake)
  # The demo-resolution bake takes minutes on two cores: stress label only.
  shadebake_test(render_teapot_stress_test
    SOURCES teapot_test.cpp
    LIBS render_test_support render_scene
    LABELS stress
    TIMEOUT 3600)
  target_compile_definitions(render_teapot_stress_test PRIVATE BAKE_EXECUTABLE="$<TARGET_FILE:bake>" TEAPOT_STRESS)
  add_dependencies(render_teapot_stress_test viewer bake)
endif()
