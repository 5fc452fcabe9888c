# Tests of the SVBRDF product (bake/svbrdf). Each runs in a few seconds in the release build.
shadebake_test(svbrdf_model_test SOURCES ward_test.cpp LIBS bake_svbrdf)
shadebake_test(svbrdf_fit_test SOURCES fit_test.cpp LIBS bake_svbrdf)
shadebake_test(svbrdf_acquisition_test SOURCES acquisition_test.cpp LIBS bake_svbrdf)
shadebake_test(svbrdf_maps_test SOURCES maps_test.cpp LIBS bake_svbrdf bake_io PkgConfig::OIIO)
shadebake_test(svbrdf_shader_fit_test SOURCES shader_fit_test.cpp LIBS bake_svbrdf)
shadebake_test(svbrdf_fit_weights_test SOURCES fit_weights_test.cpp LIBS bake_svbrdf)

# Quadratures and fits over thousands of samples: unoptimised (with the sanitizers of the debug
# preset) they would take minutes; -O1 keeps ASan and UBSan active.
foreach(t svbrdf_model_test svbrdf_fit_test svbrdf_acquisition_test svbrdf_maps_test
          svbrdf_shader_fit_test svbrdf_fit_weights_test)
  target_compile_options(${t} PRIVATE $<$<CONFIG:Debug>:-O1>)
endforeach()

# The viewer's GLSL lobe evaluations (Ward, RenderMan) against the CPU ones, on the Vulkan device.
if(TARGET render)
  shadebake_test(svbrdf_glsl_test SOURCES glsl_ward_test.cpp LIBS bake_svbrdf render_test_hooks)
endif()

# BRDF-mode renderings of the bumpmap, wood, marble and plastic teapots and the brushed sphere
# against a CPU reference that shades every pixel with the procedural shader (the `bake` and `viewer` executables, lavapipe).
if(TARGET render AND TARGET bake)
  shadebake_test(svbrdf_image_test SOURCES brdf_image_test.cpp LIBS render_test_support render_scene bake_lib)
  target_compile_definitions(svbrdf_image_test PRIVATE BAKE_EXECUTABLE="$<TARGET_FILE:bake>")
  add_dependencies(svbrdf_image_test viewer bake)
  # `bake svbrdf` as a command: defaults, --lobe, --param, errors.
  shadebake_test(svbrdf_command_test SOURCES command_test.cpp LIBS render_test_support)
  target_compile_definitions(svbrdf_command_test PRIVATE BAKE_EXECUTABLE="$<TARGET_FILE:bake>")
  add_dependencies(svbrdf_command_test bake)
endif()
