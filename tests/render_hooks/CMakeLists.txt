# What only tests need from the renderer's Vulkan internals: the GLSL checks run as compute
# pipelines (the Ward evaluation, the light-field lookup) and the deliberate invalid call that
# shows validation messages are counted. Only tests link it; the viewer does not contain it.
add_library(render_test_hooks STATIC
  compute_check.cpp
  svbrdf_glsl_check.cpp
  lightfield_probe.cpp
  renderer_hooks.cpp)
target_include_directories(render_test_hooks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(render_test_hooks
  PUBLIC render bake_lightfield_format
  PRIVATE glsl glsl_checks Vulkan::Vulkan project_options)
# The renderer's precompiled header (Vulkan-Hpp), so that these files do not each parse it.
target_precompile_headers(render_test_hooks PRIVATE ${PROJECT_SOURCE_DIR}/render/pch.hpp)
