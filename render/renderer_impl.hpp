// Renderer::Impl, shared by renderer.cpp (scene, offscreen frames, the frame recording) and
// window_target.cpp (swapchain frames). Internal to render/.
#pragma once

#include "render/display_modes.hpp"
#include "render/frame_target.hpp"
#include "render/renderer.hpp"

#include <map>

namespace render {

struct GpuObject {
  std::string name;
  GpuModel model;
  DisplayMode default_mode;
  std::map<DisplayMode, std::unique_ptr<ModeBinding>> bindings;
  std::map<DisplayMode, bool> translucent;
  float max_error = 0.0f;
};

class WindowTarget;
class UiLayer;

class Renderer::Impl {
 public:
  explicit Impl(const RendererOptions& options);
  ~Impl();

  RendererOptions options;
  VulkanContext ctx;  // first member: destroyed last
  PipelineLayouts layouts;
  vk::Format depth_format;
  vk::SampleCountFlagBits samples;
  GpuImage white, zero;
  vk::raii::Sampler default_sampler{nullptr};
  std::unique_ptr<ModeResources> mode_resources;
  std::vector<std::unique_ptr<DisplayModeRenderer>> modes;
  std::vector<GpuObject> objects;
  Bounds bounds;
  std::uint64_t overflow_total = 0;

  // Offscreen frames.
  vk::raii::RenderPass offscreen_pass{nullptr};
  CompositePipelines offscreen_composite;
  std::unique_ptr<FrameTarget> offscreen_target;
  std::unique_ptr<OffscreenOutput> offscreen_output;
  vk::raii::CommandBuffer offscreen_cmd{nullptr};
  vk::raii::Fence offscreen_fence{nullptr};
  vk::raii::QueryPool timestamps{nullptr};  // 5 per offscreen frame: start and after each pass
  PassTimes pass_times;

  std::unique_ptr<WindowTarget> window;
  std::unique_ptr<UiLayer> ui;

  DisplayModeRenderer* mode_renderer(DisplayMode mode) const;
  DisplayMode shown_mode(std::size_t object, const FrameView& view) const;
  bool any_translucent(const FrameView& view) const;
  // Fragment slots per pixel the frame targets need: the option when some object can be
  // translucent in some mode, else 1 (the k-buffer is then never written).
  std::uint32_t oit_layers_needed() const;

  // Everything up to the output pass: k-buffer reset, opaque pass, translucent pass, barriers
  // that make the results readable by the composite shader.
  void record_scene(const vk::raii::CommandBuffer& cmd, FrameTarget& target, const FrameView& view,
                    bool translucent, const vk::raii::QueryPool* timestamps = nullptr) const;

  // The output pass into `framebuffer`: composite, then (optionally) the UI.
  void record_output(const vk::raii::CommandBuffer& cmd, const FrameTarget& target, vk::RenderPass pass,
                     vk::Framebuffer framebuffer, const CompositePipelines& composite, std::uint32_t output_flags,
                     bool translucent, bool with_ui) const;

  // Adds the frame's dropped-fragment count (the frame must have finished).
  void collect_overflow(FrameTarget& target);
};

// Output flags for the composite pass (glsl/composite.frag, push constant target.w).
inline constexpr std::uint32_t kOutputStraightAlpha = 1u;
inline constexpr std::uint32_t kOutputFormatIsSrgb = 2u;

}  // namespace render
