# bake_io: images through OpenImageIO, scene files, manifest and statistics JSON (the glTF copy
# of a model is written by the surface module's write_gltf).
# Every output goes through a temporary file and a rename (atomic_file); an object's output folder
# is replaced as a whole (staged_folder), and temporaries are removed on SIGINT/SIGTERM (temporaries).
add_library(bake_io STATIC
  atomic_file.cpp
  colour.cpp
  image_io.cpp
  json_io.cpp
  manifest.cpp
  scene.cpp
  svbrdf_files.cpp
  staged_folder.cpp
  temporaries.cpp
  write_faults.cpp)
target_include_directories(bake_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(bake_io
  PUBLIC nlohmann_json::nlohmann_json glm::glm
  PRIVATE bake_confined_path PkgConfig::OIIO project_options)

# bake_confined_path: the rule for paths an input file names (inside that file's folder only).
# std only: the viewer's render_scene links it too (confined_gltf.hpp adapts it to tinygltf).
add_library(bake_confined_path STATIC confined_path.cpp)
target_include_directories(bake_confined_path PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(bake_confined_path PRIVATE project_options)

# bake_gltf_checks: what both glTF loaders share: the document checks (gltf_checks.hpp) and the
# accessor decoder (gltf_accessors.hpp).
add_library(bake_gltf_checks STATIC gltf_checks.cpp gltf_accessors.cpp)
target_include_directories(bake_gltf_checks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(bake_gltf_checks PUBLIC TinyGLTF::TinyGLTF PRIVATE nlohmann_json::nlohmann_json project_options)
