# The bake command and its glue: scene objects -> area evaluators -> the sampler -> output files.
# bake_lib holds everything but main() so tests can drive it. It needs the number types (aa) and
# the shaders and surfaces (shaders, surface, shading).
add_library(bake_lib STATIC
  auto_analysis.cpp auto_command.cpp auto_resolution.cpp  # bake auto (evidence)
  chart_coverage.cpp
  command_args.cpp  # shared by the texture, lightfield and svbrdf commands
  fanout_commands.cpp  # bake plan, run, merge
  job.cpp plan.cpp  # typed jobs: what every command plans, runs and merges
  lightfield_command.cpp
  lightfield_outputs.cpp
  progress_bar.cpp
  scene_object.cpp
  shader_evaluator.cpp
  svbrdf_command.cpp
  texture_command.cpp
  texture_outputs.cpp
  world_surface.cpp)
target_include_directories(bake_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bake_lib
  PUBLIC bake_sample bake_io bake_svbrdf bake_aa shaders surface shading glm::glm
  PRIVATE project_options)
if(TARGET CLI11::CLI11)
  target_link_libraries(bake_lib PUBLIC CLI11::CLI11)
endif()

target_link_libraries(bake_lib PUBLIC bake_lightfield_acquisition)  # `bake lightfield`

add_executable(bake main.cpp)
target_link_libraries(bake PRIVATE bake_lib project_options)
