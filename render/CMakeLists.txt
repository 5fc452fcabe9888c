# render_scene: what the viewer reads from files (glTF, images, bake manifests) and the camera;
# no Vulkan, so tests' CPU references link it cheaply.
add_library(render_scene STATIC
  baked_lightfield.cpp
  image.cpp
  gltf_model.cpp
  svbrdf_scene.cpp
  view_scene.cpp)
target_include_directories(render_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(render_scene
  PUBLIC glm::glm bake_lightfield_format bake_io
  PRIVATE glsl bake_confined_path bake_gltf_checks TinyGLTF::TinyGLTF PkgConfig::OIIO nlohmann_json::nlohmann_json project_options)

# render: the Vulkan renderer. The only place that includes vulkan_raii.hpp, through a
# precompiled header; keep the number of translation units small.
add_library(render STATIC
  vulkan_context.cpp
  gpu_resources.cpp
  pipelines.cpp
  pipeline_builder.cpp
  descriptor_writer.cpp
  display_modes.cpp
  texture_mode.cpp
  lightfield_mode.cpp
  gltf_mode.cpp
  svbrdf_mode.cpp
  frame_target.cpp
  renderer.cpp
  window_target.cpp
  ui_layer.cpp)
target_precompile_headers(render PRIVATE pch.hpp)
# Vulkan-Hpp's structs as plain aggregates, built with C++20 designated initialisers (the field
# names say what each value is). PUBLIC: every file that includes the library's internal headers
# (tests/render_hooks does) must see the same structs.
target_compile_definitions(render PUBLIC VULKAN_HPP_NO_CONSTRUCTORS)
target_link_libraries(render
  PUBLIC render_scene Vulkan::Headers
  PRIVATE glsl PkgConfig::OIIO PkgConfig::IMGUI Vulkan::Vulkan project_options)  # libimgui.a needs libvulkan after it
