# Stress tests, label "stress": not in the default run.
#   ctest --preset stress-debug -R '^stress_'      (ASan + UBSan; the whole stress label also
#                                                   runs the other modules' long stress tests)
# The stress checks on ordinary bakes: quick, in the default run.
shadebake_test(stress_smoke_test
  SOURCES chart_edge_test.cpp
  LIBS bake_lib)
shadebake_test(stress_extreme_params
  SOURCES extreme_params_test.cpp
  LIBS bake_lib
  LABELS stress TIMEOUT 3600)
if(TARGET render_scene)
  shadebake_test(stress_hostile_meshes
    SOURCES hostile_mesh_test.cpp
    LIBS bake_lib render_scene PkgConfig::OIIO
    LABELS stress TIMEOUT 3600)
  add_dependencies(stress_hostile_meshes bake)
endif()
