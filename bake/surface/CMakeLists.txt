# Parametric surfaces, the Utah teapot, glTF meshes in UV space, and glTF output.
add_library(surface STATIC
  triangle_mesh.cpp patch.cpp bezier_block.cpp parametric_surface.cpp teapot.cpp mesh_surface.cpp gltf_read.cpp gltf_write.cpp)
target_link_libraries(surface PUBLIC shading PRIVATE bake_confined_path bake_gltf_checks TinyGLTF::TinyGLTF glm::glm nlohmann_json::nlohmann_json)
target_link_libraries(surface PUBLIC project_options)
