// The Vulkan renderer: picks a device (a discrete GPU when there is one, lavapipe otherwise),
// uploads a ViewScene, and draws frames either offscreen (headless PNGs) or into a window's
// swapchain, through one code path (record_scene + the output pass). This header does not
// include Vulkan-Hpp; only the C handle types of <vulkan/vulkan_core.h> appear, for the window
// system's surface.
#pragma once

#include "render/camera.hpp"
#include "render/view_scene.hpp"

#include <vulkan/vulkan_core.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace render {

struct RendererOptions {
  bool validation = false;  // Khronos validation layer + a messenger that counts messages
  // Multisampling wanted (clamped to what the device supports; 1 = off). 0: the default, 4 on a
  // GPU and 1 on a CPU device such as lavapipe, where 4x costs about 3x the frame time.
  int samples = 0;
  int oit_layers = 8;         // translucent fragments kept per pixel (1..16)
  std::string device_filter;  // use the first device whose name contains this

  // Window only: the instance extensions the window system needs and a function that creates the
  // window's surface for an instance.
  std::vector<std::string> instance_extensions;
  std::function<VkSurfaceKHR(VkInstance)> create_surface;
  bool vsync = true;
};

struct FrameView {
  OrbitCamera camera;
  glm::vec4 background{0.05f, 0.05f, 0.06f, 1.0f};  // linear RGB, straight alpha
  std::vector<DisplayMode> modes;                   // per object; missing or unavailable: the object's own mode
  bool error_overlay = false;                       // texture mode: the baked error map as a heat map
  // Its scale, log2 of the bound width at the darkest and brightest colour; the default is
  // error.png's (bake/io/colour.hpp): 2^-12 .. 1.
  glm::vec2 error_range_log2{-12.0f, 0.0f};
  // Lit display modes (svbrdf): the lights in world space; the viewer starts from the scene's and
  // moves them.
  std::vector<SceneLight> lights;
};

// 8-bit RGBA, sRGB-encoded, straight alpha, top row first.
struct RgbaImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;
};

// Device time of the passes of the last offscreen frame, from timestamp queries (milliseconds).
struct PassTimes {
  double opaque = 0.0;       // k-buffer reset, opaque pass with its resolves
  double translucent = 0.0;  // translucent pass (0 when no object is translucent)
  double output = 0.0;       // composite into the 8-bit output image
  double readback = 0.0;     // copy to host memory
  double total() const { return opaque + translucent + output + readback; }
};

struct WindowFrameResult {
  bool presented = false;  // false when the window is minimised or the swapchain was rebuilt
  bool screenshot_written = false;
};

class Renderer {
 public:
  explicit Renderer(const RendererOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  std::string device_name() const;
  std::string device_type() const;  // "discrete GPU", "integrated GPU", "CPU", ...
  int samples() const;              // multisampling in use
  bool validation_enabled() const;
  std::size_t validation_messages() const;  // warnings and errors from the messenger so far
  std::uint64_t oit_overflow() const;       // translucent fragments dropped (slots full), all frames
  // Problems that did not stop a frame, each reported once (and printed to stderr), e.g. more
  // distant and point lights in a frame than the svbrdf mode shows.
  std::vector<std::string> warnings() const;

  // Uploads the scene (geometry, textures, one binding per object and display mode). Replaces
  // what was loaded before.
  void load(const ViewScene& scene);

  // The display modes an object can be shown in by this renderer, its load-time mode first.
  std::vector<DisplayMode> object_modes(std::size_t object) const;
  // The mode `view` shows the object in.
  DisplayMode shown_mode(std::size_t object, const FrameView& view) const;

  // Renders one frame offscreen and reads it back (waits for the GPU).
  RgbaImage render_offscreen(const FrameView& view, int width, int height);
  PassTimes last_pass_times() const;
  // Whether the last offscreen frame went through the composite pass (translucent fragments or a
  // see-through background) rather than being copied out of the opaque pass's image.
  bool last_frame_composited() const;

  // Window (needs RendererOptions::create_surface). init_ui creates the swapchain for a
  // framebuffer of width x height and starts Dear ImGui's Vulkan backend (after
  // ImGui::CreateContext and the platform backend); draw_window_frame then draws
  // ImGui::GetDrawData() over each frame. A screenshot path saves that frame as PNG.
  void init_ui(int width, int height);
  void begin_ui_frame();  // the backend's part of a new ImGui frame
  void shutdown_ui();     // before ImGui::DestroyContext
  WindowFrameResult draw_window_frame(const FrameView& view, int width, int height,
                                      const std::filesystem::path* screenshot = nullptr);
  void wait_idle();

  class Impl;

 private:
  friend struct RendererTestHooks;  // tests/render_hooks: calls on the device no product code makes
  std::unique_ptr<Impl> impl_;
};

}  // namespace render
