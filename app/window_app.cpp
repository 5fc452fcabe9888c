#include "window_app.hpp"

#include "frame_stats.hpp"
#include "initial_view.hpp"
#include "light_controls.hpp"
#include "orbit_controls.hpp"
#include "ui_panel.hpp"

#include "render/renderer.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <deque>
#include <stdexcept>
#include <string>

namespace viewer {
namespace {

// What the GLFW callbacks change.
struct WindowState {
  const render::ViewScene* scene = nullptr;
  render::Renderer* renderer = nullptr;
  render::FrameView* view = nullptr;
  render::OrbitCamera home;
  OrbitControls controls;
  bool screenshot_requested = false;
  int height = 1;
  bool moving_light = false;  // Alt + drag moves the first distant light
  double light_x = 0.0, light_y = 0.0;
};

// Turns the first distant light by (d_azimuth, d_elevation) degrees.
void turn_light(WindowState& s, double d_azimuth, double d_elevation) {
  render::SceneLight* l = first_distant(s.view->lights);
  if (!l) return;
  const glm::dvec2 a = light_angles(*l);
  set_light_angles(*l, a.x + d_azimuth, std::clamp(a.y + d_elevation, -89.0, 89.0));
}

WindowState& state_of(GLFWwindow* w) { return *static_cast<WindowState*>(glfwGetWindowUserPointer(w)); }

void cycle_mode(WindowState& s) {
  // The next mode after the first object's current one, applied to every object that has it.
  const std::vector<render::DisplayMode> all = {render::DisplayMode::Texture, render::DisplayMode::Gltf,
                                                render::DisplayMode::Svbrdf, render::DisplayMode::Lightfield};
  const render::DisplayMode now = s.view->modes.empty() ? all.front() : s.view->modes.front();
  std::size_t i = 0;
  while (i < all.size() && all[i] != now) ++i;
  s.view->modes = modes_for(*s.renderer, s.scene->objects.size(), all[(i + 1) % all.size()]);
}

void on_key(GLFWwindow* w, int key, int, int action, int) {
  if (action != GLFW_PRESS) return;
  if (ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureKeyboard) return;
  WindowState& s = state_of(w);
  switch (key) {
    case GLFW_KEY_F12:
    case GLFW_KEY_P:
      s.screenshot_requested = true;
      break;
    case GLFW_KEY_M:
      cycle_mode(s);
      break;
    case GLFW_KEY_1:
      s.view->modes = modes_for(*s.renderer, s.scene->objects.size(), render::DisplayMode::Texture);
      break;
    case GLFW_KEY_2:
      s.view->modes = modes_for(*s.renderer, s.scene->objects.size(), render::DisplayMode::Gltf);
      break;
    case GLFW_KEY_3:
      s.view->modes = modes_for(*s.renderer, s.scene->objects.size(), render::DisplayMode::Svbrdf);
      break;
    case GLFW_KEY_LEFT:
      turn_light(s, -5.0, 0.0);
      break;
    case GLFW_KEY_RIGHT:
      turn_light(s, 5.0, 0.0);
      break;
    case GLFW_KEY_UP:
      turn_light(s, 0.0, 5.0);
      break;
    case GLFW_KEY_DOWN:
      turn_light(s, 0.0, -5.0);
      break;
    case GLFW_KEY_4:
      s.view->modes = modes_for(*s.renderer, s.scene->objects.size(), render::DisplayMode::Lightfield);
      break;
    case GLFW_KEY_E:
      s.view->error_overlay = !s.view->error_overlay;
      break;
    case GLFW_KEY_R:
      s.view->camera = s.home;
      break;
    case GLFW_KEY_ESCAPE:
    case GLFW_KEY_Q:
      glfwSetWindowShouldClose(w, GLFW_TRUE);
      break;
    default:
      break;
  }
}

void on_mouse_button(GLFWwindow* w, int button, int action, int mods) {
  WindowState& s = state_of(w);
  if (action == GLFW_RELEASE) {
    s.controls.release();
    s.moving_light = false;
    return;
  }
  if (ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureMouse) return;
  double x, y;
  glfwGetCursorPos(w, &x, &y);
  if (button == GLFW_MOUSE_BUTTON_LEFT && (mods & GLFW_MOD_ALT)) {
    s.moving_light = true;
    s.light_x = x, s.light_y = y;
    return;
  }
  const bool pan = button != GLFW_MOUSE_BUTTON_LEFT || (mods & (GLFW_MOD_SHIFT | GLFW_MOD_CONTROL));
  s.controls.press(pan, x, y);
}

void on_cursor(GLFWwindow* w, double x, double y) {
  WindowState& s = state_of(w);
  if (s.moving_light) {  // 180 degrees per window height
    const double k = 180.0 / std::max(1, s.height);
    turn_light(s, (x - s.light_x) * k, -(y - s.light_y) * k);
    s.light_x = x, s.light_y = y;
    return;
  }
  s.controls.move(s.view->camera, x, y, s.height);
  s.controls.track(x, y);
}

void on_scroll(GLFWwindow* w, double, double dy) {
  if (ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureMouse) return;
  OrbitControls::zoom(state_of(w).view->camera, dy);
}

// GLFW errors before the window exists become part of the one-line failure message; later ones
// are printed as they come.
std::string g_glfw_error;
bool g_window_open = false;
void on_glfw_error(int code, const char* text) {
  g_glfw_error = text ? text : "error " + std::to_string(code);
  if (g_window_open) std::fprintf(stderr, "viewer: GLFW: %s\n", g_glfw_error.c_str());
}

}  // namespace

int run_window(const render::ViewScene& scene, const Options& options) {
  glfwSetErrorCallback(&on_glfw_error);
  if (!glfwInit()) throw std::runtime_error("cannot open a window (" + g_glfw_error + "); use --headless");
  struct GlfwTerminate {
    ~GlfwTerminate() { glfwTerminate(); }
  } terminate_glfw;
  if (!glfwVulkanSupported()) throw std::runtime_error("GLFW finds no Vulkan loader for windows");
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  const std::string title = "shadebake viewer - " + scene.name;
  GLFWwindow* window = glfwCreateWindow(options.width, options.height, title.c_str(), nullptr, nullptr);
  if (!window) throw std::runtime_error("cannot create a window (" + g_glfw_error + "); use --headless");
  g_window_open = true;
  struct WindowDestroy {
    GLFWwindow* w;
    ~WindowDestroy() { glfwDestroyWindow(w); }
  } destroy_window{window};

  render::RendererOptions ro;
  ro.validation = options.validate;
  ro.samples = options.samples;
  ro.oit_layers = options.oit_layers;
  ro.device_filter = options.device;
  ro.vsync = options.vsync;
  std::uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  if (!names) throw std::runtime_error("GLFW cannot present with Vulkan on this display");
  for (std::uint32_t i = 0; i < count; ++i) ro.instance_extensions.emplace_back(names[i]);
  ro.create_surface = [window](VkInstance instance) {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    return glfwCreateWindowSurface(instance, window, nullptr, &surface) == VK_SUCCESS ? surface : VK_NULL_HANDLE;
  };

  render::Renderer renderer(ro);
  renderer.load(scene);
  render::FrameView view = initial_view(scene, renderer, options);
  view.background.a = 1.0f;  // a window shows an opaque image

  WindowState state;
  state.scene = &scene;
  state.renderer = &renderer;
  state.view = &view;
  state.home = view.camera;
  glfwSetWindowUserPointer(window, &state);
  // Ours first: ImGui's GLFW backend chains to the callbacks installed before it.
  glfwSetKeyCallback(window, &on_key);
  glfwSetMouseButtonCallback(window, &on_mouse_button);
  glfwSetCursorPosCallback(window, &on_cursor);
  glfwSetScrollCallback(window, &on_scroll);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the working directory
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForVulkan(window, true);
  {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window, &w, &h);
    renderer.init_ui(w, h);
  }

  PanelState panel{scene, renderer, view, 0.0, 0, false, {}};
  std::deque<double> recent;   // frame periods for the panel
  std::vector<double> all_ms;  // every frame period (the exit summary)
  long presented = 0, screenshots = 0;
  int status = 0;
  auto last = std::chrono::steady_clock::now();
  while (!glfwWindowShouldClose(window)) {
    glfwPollEvents();
    int fb_width = 0, fb_height = 0;
    glfwGetFramebufferSize(window, &fb_width, &fb_height);
    state.height = fb_height;

    renderer.begin_ui_frame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    panel.frame_ms = median(std::vector<double>(recent.begin(), recent.end()));
    panel.presented = presented;
    draw_panel(panel);
    ImGui::Render();
    if (panel.screenshot_requested) state.screenshot_requested = true, panel.screenshot_requested = false;

    std::filesystem::path shot;
    if (state.screenshot_requested)
      shot = options.screenshot_path ? *options.screenshot_path
                                     : std::filesystem::path("screenshot-" + std::to_string(screenshots + 1) + ".png");
    const render::WindowFrameResult r =
        renderer.draw_window_frame(view, fb_width, fb_height, state.screenshot_requested ? &shot : nullptr);
    if (r.screenshot_written) {
      ++screenshots;
      state.screenshot_requested = false;
      panel.last_screenshot = shot.string();
      std::printf("viewer: saved screenshot %s at frame %ld\n", shot.string().c_str(), presented);
    }
    if (r.presented) {
      ++presented;
      const auto now = std::chrono::steady_clock::now();
      const double ms = std::chrono::duration<double, std::milli>(now - last).count();
      last = now;
      if (presented > 1) {  // the first period includes start-up
        all_ms.push_back(ms);
        recent.push_back(ms);
        if (recent.size() > 120) recent.pop_front();
      }
    }
    if (!r.presented && fb_width == 0) glfwWaitEventsTimeout(0.05);  // minimised
    if (options.frames > 0 && presented >= options.frames) break;
  }
  renderer.wait_idle();
  renderer.shutdown_ui();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();

  const double med = median(all_ms);
  std::printf(
      "viewer: presented %ld frames at %dx%d on %s (%s), %d samples; window frame time median %.3f ms (%.1f fps)\n",
      presented, int(options.width), int(options.height), renderer.device_name().c_str(),
      renderer.device_type().c_str(), renderer.samples(), med, med > 0 ? 1000.0 / med : 0.0);
  for (const std::string& w : scene.warnings) std::fprintf(stderr, "viewer: warning: %s\n", w.c_str());
  if (renderer.validation_enabled()) {
    std::printf("viewer: validation messages: %zu\n", renderer.validation_messages());
    if (renderer.validation_messages() > 0) status = 3;
  }
  return status;
}

}  // namespace viewer
