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

// Where the frame's colour image goes after record_scene: read by the composite shader (with
// translucent fragments, or for straight alpha over a see-through background), or copied out as
// it is (already the output: 8-bit sRGB, and straight alpha because everything is opaque).
enum class SceneOutput { Composite, Copy };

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

  // Records a warning and prints it (ModeResources::warn).
  void warn(const std::string& text);
  DisplayModeRenderer* mode_renderer(DisplayMode mode) const;
  DisplayMode shown_mode(std::size_t object, const FrameView& view) const;
  bool any_translucent(const FrameView& view) const;
  // The frame needs the composite pass: translucent fragments to blend, or a background that is
  // not opaque (the opaque image is premultiplied; the output has straight alpha).
  bool needs_composite(const FrameView& view) const;
  // Fragment slots per pixel the frame targets need: the option when some object can be
  // translucent in some mode, else 1 (the k-buffer is then never written).
  std::uint32_t oit_layers_needed() const;

  // Everything up to the output pass: k-buffer reset (only with translucency), opaque pass,
  // translucent pass, and the barrier that hands the colour image to `output` (SHADER_READ_ONLY
  // for the composite shader, TRANSFER_SRC for a copy).
  void record_scene(const vk::raii::CommandBuffer& cmd, FrameTarget& target, const FrameView& view, bool translucent,
                    SceneOutput output, const vk::raii::QueryPool* timestamps = nullptr) const;

  // The output pass into `framebuffer`: composite, then (optionally) the UI.
  void record_output(const vk::raii::CommandBuffer& cmd, const FrameTarget& target, vk::RenderPass pass,
                     vk::Framebuffer framebuffer, const CompositePipelines& composite, std::uint32_t output_flags,
                     bool translucent, bool with_ui) const;

  // Only the UI, in a pass that keeps the image's contents (a frame copied in).
  void record_ui_pass(const vk::raii::CommandBuffer& cmd, vk::RenderPass pass, vk::Framebuffer framebuffer,
                      vk::Extent2D extent) const;
  // Adds the frame's dropped-fragment count (the frame must have finished).
  void collect_overflow(FrameTarget& target);
};

// Output flags for the composite pass (glsl/composite.frag, push constant target.w).
inline constexpr std::uint32_t kOutputStraightAlpha = 1u;
inline constexpr std::uint32_t kOutputFormatIsSrgb = 2u;

}  // namespace render
