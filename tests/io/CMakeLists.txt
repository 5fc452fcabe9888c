shadebake_test(io_test
  SOURCES io_test.cpp staged_folder_test.cpp
  LIBS bake_io)
# The confinement rule for paths an input names; the glTF loaders' cases are in
# tests/surface and tests/render (gltf_confinement_cases.inc here, shared by both).
shadebake_test(io_confined_path_test
  SOURCES confined_path_test.cpp
  LIBS bake_confined_path)
