# RenderMan-style built-ins over the number types (vectors, colours, duals, noise, spline, lights).
add_library(shading STATIC noise.cpp noise_block.cpp normalize_block.cpp spline_block.cpp
            symbol_free_vectors.cpp)
target_include_directories(shading PUBLIC ${PROJECT_SOURCE_DIR}/bake)
target_link_libraries(shading PUBLIC bake_aa project_options)
