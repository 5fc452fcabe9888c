# The procedural shaders, the registry, and the evaluation entry point the sampler calls.
#
# Every shader is listed once, here, as <file>:<Type>: bake/shaders/<file>.hpp defines
# struct shaders::<Type> (see shader.hpp for what it holds). From this list CMake generates each
# shader's instantiation unit for the library's number types (instantiate_shader.cpp.in) and
# shaders/all_shaders.hpp (all_shaders.hpp.in: the headers and the type list AllShaders, which
# the registry's table and the tests' MPFR dispatch are built from). Adding a shader touches two
# places: its header and one entry of this list.
set(SHADEBAKE_SHADERS
  screen:Screen wood:Wood marble:Marble eroded:Eroded bumpmap:Bumpmap
  plastic:Plastic matte:Matte checker:Checker brushed:Brushed stripes:Stripes)

set(generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(instantiations)
set(SHADER_INCLUDES "")
set(shader_types)
foreach(entry IN LISTS SHADEBAKE_SHADERS)
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 SHADER_FILE)
  list(GET parts 1 SHADER_TYPE)
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${SHADER_FILE}.hpp)
    message(FATAL_ERROR "SHADEBAKE_SHADERS names ${SHADER_FILE}:${SHADER_TYPE}, but there is no bake/shaders/${SHADER_FILE}.hpp")
  endif()
  configure_file(instantiate_shader.cpp.in ${generated}/shaders/instantiate_${SHADER_FILE}.cpp @ONLY)
  list(APPEND instantiations ${generated}/shaders/instantiate_${SHADER_FILE}.cpp)
  string(APPEND SHADER_INCLUDES "#include \"shaders/${SHADER_FILE}.hpp\"\n")
  list(APPEND shader_types ${SHADER_TYPE})
endforeach()
list(JOIN shader_types ", " SHADER_TYPE_LIST)
configure_file(all_shaders.hpp.in ${generated}/shaders/all_shaders.hpp @ONLY)

add_library(shaders STATIC params.cpp registry.cpp evaluate.cpp ${instantiations})
target_include_directories(shaders PUBLIC ${generated})
target_link_libraries(shaders PUBLIC shading surface nlohmann_json::nlohmann_json project_options)

# On-demand timing tool (not built by default): point vs AA vs IA sample cost per shader.
add_executable(shader_cost EXCLUDE_FROM_ALL tools/shader_cost.cpp)
target_link_libraries(shader_cost PRIVATE shaders surface project_options)
