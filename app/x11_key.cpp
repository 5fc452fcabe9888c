#include "x11_key.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <X11/Xlib.h>
#include <X11/keysym.h>

// GLFW's native X11 accessors, declared here rather than through glfw3native.h, which also pulls
// in the XRandR headers (not installed with libglfw3-dev).
extern "C" {
Display* glfwGetX11Display(void);
Window glfwGetX11Window(GLFWwindow* window);
}

namespace viewer {

bool send_screenshot_key(GLFWwindow* window) {
  Display* display = glfwGetX11Display();
  const Window xwindow = glfwGetX11Window(window);
  if (!display || !xwindow) return false;
  XKeyEvent key{};
  key.display = display;
  key.window = xwindow;
  key.root = DefaultRootWindow(display);
  key.subwindow = None;
  key.time = CurrentTime;
  key.same_screen = True;
  key.keycode = XKeysymToKeycode(display, XK_F12);
  if (key.keycode == 0) return false;
  key.type = KeyPress;
  XSendEvent(display, xwindow, True, KeyPressMask, reinterpret_cast<XEvent*>(&key));
  key.type = KeyRelease;
  XSendEvent(display, xwindow, True, KeyReleaseMask, reinterpret_cast<XEvent*>(&key));
  XSync(display, False);  // the events are in the client's queue when this returns
  return true;
}

}  // namespace viewer
