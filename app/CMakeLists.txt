# The viewer: a GLFW window with an orbit camera and a Dear ImGui panel, or headless PNGs.
find_package(X11 REQUIRED)  # tests press the screenshot key through the X server (x11_key.cpp)

add_executable(viewer
  main.cpp
  viewer_options.cpp
  initial_view.cpp
  headless.cpp
  window_app.cpp
  orbit_controls.cpp
  ui_panel.cpp
  light_controls.cpp
  x11_key.cpp)
target_link_libraries(viewer PRIVATE render render_scene glfw PkgConfig::IMGUI CLI11::CLI11 X11::X11 project_options)
