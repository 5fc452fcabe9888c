# Light-field tests: slab geometry, container, BVH, lookup, resampling. Each runs in well under a
# second or two in release.
find_package(ZLIB REQUIRED)          # the container test recomputes CRCs of edited files
find_package(Imath CONFIG REQUIRED)  # and reads half floats


shadebake_test(lightfield_geometry_test SOURCES test_slab_geometry.cpp LIBS bake_lightfield_format LABELS lightfield)
shadebake_test(lightfield_container_test SOURCES test_container.cpp LIBS bake_lightfield_format ZLIB::ZLIB Imath::Imath LABELS lightfield)
shadebake_test(lightfield_lookup_test SOURCES test_quadrilinear.cpp LIBS bake_lightfield_format LABELS lightfield)
