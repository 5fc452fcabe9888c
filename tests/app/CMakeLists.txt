# The viewer executable: window under xvfb-run, command line, errors without a display.
shadebake_test(viewer_app_test
  SOURCES window_test.cpp command_line_test.cpp
  LIBS render_test_support render_scene)
add_dependencies(viewer_app_test viewer)
