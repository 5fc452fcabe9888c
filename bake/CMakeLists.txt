# The bake command in four libraries, one per folder, each depending only on those before it:
#   scene/  scene objects in world space, their shader evaluators and chart coverage (the glue
#           between the scene file and the sampler);
#   auto/   bake auto's analyses: which products a material needs, the resolution a camera resolves;
#   jobs/   typed jobs, plans and the merge into the manifest, and one runner per product with
#           its output writers;
#   cmd/    the command lines (one *_command per subcommand) and main().
# bake_lib is all of them, for the tests.
add_library(bake_scene STATIC
  scene/chart_coverage.cpp scene/bake_object.cpp scene/shader_evaluator.cpp scene/world_surface.cpp)
target_include_directories(bake_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bake_scene
  PUBLIC bake_sample bake_io bake_aa shaders surface shading glm::glm
  PRIVATE project_options)

add_library(bake_auto STATIC auto/auto_analysis.cpp auto/auto_resolution.cpp auto/lightfield_resolution.cpp)
target_link_libraries(bake_auto PUBLIC bake_scene PRIVATE bake_lightfield project_options)

add_library(bake_jobs STATIC
  jobs/job.cpp jobs/plan.cpp jobs/progress_bar.cpp
  jobs/texture_job.cpp jobs/texture_outputs.cpp
  jobs/lightfield_job.cpp jobs/lightfield_outputs.cpp
  jobs/svbrdf_job.cpp)
target_link_libraries(bake_jobs
  PUBLIC bake_scene bake_svbrdf bake_lightfield_acquisition
  PRIVATE project_options)

add_library(bake_cmd STATIC
  cmd/auto_command.cpp cmd/command_args.cpp cmd/fanout_commands.cpp cmd/lightfield_command.cpp
  cmd/svbrdf_command.cpp cmd/texture_command.cpp)
target_link_libraries(bake_cmd PUBLIC bake_jobs bake_auto CLI11::CLI11 PRIVATE project_options)

add_library(bake_lib INTERFACE)
target_link_libraries(bake_lib INTERFACE bake_cmd)

add_executable(bake cmd/main.cpp)
target_link_libraries(bake PRIVATE bake_cmd project_options)
