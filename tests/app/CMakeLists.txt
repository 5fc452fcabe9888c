# The viewer executable: window under xvfb-run, command line, errors without a display.

# Presses the viewer's keys through the X server from outside (the viewer holds no test hook for it).
find_package(X11 REQUIRED)
add_executable(x11_window_driver x11_window_driver.cpp)
target_link_libraries(x11_window_driver PRIVATE X11::X11 project_options)

shadebake_test(viewer_app_test
  SOURCES window_test.cpp command_line_test.cpp
  LIBS render_test_support render_scene)
add_dependencies(viewer_app_test viewer x11_window_driver)
target_compile_definitions(viewer_app_test PRIVATE X11_WINDOW_DRIVER="$<TARGET_FILE:x11_window_driver>")
