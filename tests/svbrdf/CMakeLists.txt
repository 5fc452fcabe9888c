shadebake_test(svbrdf_model_test SOURCES ward_test.cpp LIBS bake_svbrdf)
shadebake_test(svbrdf_fit_test SOURCES fit_test.cpp LIBS bake_svbrdf)
shadebake_test(svbrdf_acquisition_test SOURCES acquisition_test.cpp LIBS bake_svbrdf)
shadebake_test(svbrdf_maps_test SOURCES maps_test.cpp LIBS bake_svbrdf PkgConfig::OIIO)
