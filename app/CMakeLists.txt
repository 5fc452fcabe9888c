# The viewer: a GLFW window with an orbit camera and a Dear ImGui panel, or headless PNGs.
add_executable(viewer
  main.cpp
  viewer_options.cpp
  initial_view.cpp
  headless.cpp
  window_app.cpp
  orbit_controls.cpp
  ui_panel.cpp
  light_controls.cpp)
target_link_libraries(viewer PRIVATE render render_scene glfw PkgConfig::IMGUI CLI11::CLI11 project_options)
