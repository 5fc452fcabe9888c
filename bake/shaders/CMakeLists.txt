# The procedural shaders (one .cpp each: registration + instantiation), the registry, and the
# evaluation entry point the sampler calls.
add_library(shaders STATIC
  params.cpp registry.cpp evaluate.cpp
  screen.cpp wood.cpp marble.cpp eroded.cpp bumpmap.cpp plastic.cpp matte.cpp checker.cpp brushed.cpp)
target_link_libraries(shaders PUBLIC shading surface nlohmann_json::nlohmann_json project_options)

# On-demand timing tool (not built by default): point vs AA vs IA sample cost per shader.
add_executable(shader_cost EXCLUDE_FROM_ALL tools/shader_cost.cpp)
target_link_libraries(shader_cost PRIVATE shaders surface project_options)
