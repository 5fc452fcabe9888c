// Renderer::Impl: renderer.cpp's state (scene, offscreen frames, the frame recording); the
// swapchain frames (window_target.cpp) see it as a FrameRecorder. Internal to render/.
#pragma once

#include "render/display_modes.hpp"
#include "render/frame_recorder.hpp"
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

// The renderer's state: the device, the display modes, the loaded scene, the offscreen and
// window outputs. Its data is Renderer's alone (a friend: Impl is its implementation); the window
// target reaches it only through FrameRecorder.
class Renderer::Impl final : public FrameRecorder {
 public:
  explicit Impl(const RendererOptions& options);
  ~Impl() override;

  // FrameRecorder.
  const VulkanContext& context() const override { return ctx; }
  const PipelineLayouts& layouts() const override { return layouts_; }
  std::unique_ptr<FrameTarget> create_frame_target(vk::Extent2D extent) const override;
  bool any_translucent(const FrameView& view) const override;
  bool needs_composite(const FrameView& view) const override;
  void record_scene(const vk::raii::CommandBuffer& cmd, FrameTarget& target, const FrameView& view, bool translucent,
                    SceneOutput output, const vk::raii::QueryPool* timestamps = nullptr) const override;
  void record_output(const vk::raii::CommandBuffer& cmd, const FrameTarget& target, vk::RenderPass pass,
                     vk::Framebuffer framebuffer, const CompositePipelines& composite, std::uint32_t output_flags,
                     bool translucent, bool with_ui) const override;
  void record_ui_pass(const vk::raii::CommandBuffer& cmd, vk::RenderPass pass, vk::Framebuffer framebuffer,
                      vk::Extent2D extent) const override;
  void collect_overflow(FrameTarget& target) override;
  void set_ui_image_count(std::uint32_t count) override;

 private:
  friend class Renderer;

  // Records a warning and prints it (ModeResources::warn).
  void warn(const std::string& text);
  DisplayModeRenderer* mode_renderer(DisplayMode mode) const;
  DisplayMode shown_mode(std::size_t object, const FrameView& view) const;
  // Fragment slots per pixel the frame targets need: the option when some object can be
  // translucent in some mode, else 1 (the k-buffer is then never written).
  std::uint32_t oit_layers_needed() const;

  RendererOptions options;
  VulkanContext ctx;  // first member: destroyed last
  PipelineLayouts layouts_;
  vk::Format depth_format;
  vk::SampleCountFlagBits samples;
  GpuImage white, zero;
  vk::raii::Sampler default_sampler{nullptr};
  std::unique_ptr<ModeResources> mode_resources;
  std::vector<std::unique_ptr<DisplayModeRenderer>> modes;
  std::vector<GpuObject> objects;
  Bounds bounds;
  std::uint64_t overflow_total = 0;
  std::vector<std::string> warnings;  // Renderer::warnings()

  // Offscreen frames.
  vk::raii::RenderPass offscreen_pass{nullptr};
  CompositePipelines offscreen_composite;
  std::unique_ptr<FrameTarget> offscreen_target;
  std::unique_ptr<OffscreenOutput> offscreen_output;
  vk::raii::CommandBuffer offscreen_cmd{nullptr};
  vk::raii::Fence offscreen_fence{nullptr};
  vk::raii::QueryPool timestamps{nullptr};  // 5 per offscreen frame: start and after each pass
  PassTimes pass_times;
  bool composited = false;

  std::unique_ptr<WindowTarget> window;
  std::unique_ptr<UiLayer> ui;
};

}  // namespace render
