// Presses and releases a key by sending X11 key events to the window, so tests drive the real
// GLFW key path (X server -> glfwPollEvents -> key callback). Kept in its own file because Xlib's
// macros (None, Bool, KeyPress, ...) collide with other headers.
#pragma once

struct GLFWwindow;

namespace viewer {

// Sends F12 (the screenshot key) and waits until the X server has queued the events for the
// window. Returns false when the window is not an X11 window.
bool send_screenshot_key(GLFWwindow* window);

}  // namespace viewer
