# bake_io: images through OpenImageIO, scene files, manifest and statistics JSON (the glTF copy
# of a model is written by the surface module's write_gltf).
# Every output goes through a temporary file and a rename (atomic_file).
add_library(bake_io STATIC
  atomic_file.cpp
  colour.cpp
  image_io.cpp
  json_io.cpp
  manifest.cpp
  scene.cpp)
target_include_directories(bake_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(bake_io
  PUBLIC nlohmann_json::nlohmann_json glm::glm
  PRIVATE PkgConfig::OIIO project_options)
