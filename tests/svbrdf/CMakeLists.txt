# Tests of the SVBRDF product (bake/svbrdf). Each runs in a few seconds in the release build.
shadebake_test(svbrdf_model_test SOURCES ward_test.cpp LIBS bake_svbrdf)
shadebake_test(svbrdf_fit_test SOURCES fit_test.cpp LIBS bake_svbrdf)
shadebake_test(svbrdf_acquisition_test SOURCES acquisition_test.cpp LIBS bake_svbrdf)
shadebake_test(svbrdf_maps_test SOURCES maps_test.cpp LIBS bake_svbrdf bake_io PkgConfig::OIIO)
shadebake_test(svbrdf_shader_fit_test SOURCES shader_fit_test.cpp LIBS bake_svbrdf)

# Quadratures and fits over thousands of samples: unoptimised (with the sanitizers of the debug
# preset) they would take minutes; -O1 keeps ASan and UBSan active.
foreach(t svbrdf_model_test svbrdf_fit_test svbrdf_acquisition_test svbrdf_maps_test
          svbrdf_shader_fit_test)
  target_compile_options(${t} PRIVATE $<$<CONFIG:Debug>:-O1>)
endforeach()

# Must show 3: the viewer's GLSL Ward evaluation against the CPU one, on the Vulkan device.
if(TARGET render)
  shadebake_test(svbrdf_glsl_test SOURCES glsl_ward_test.cpp LIBS bake_svbrdf render)
endif()
