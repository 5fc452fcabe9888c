// What an output target (the window's swapchain) needs from the renderer: the device, the frame
// targets it draws into, and the recording of a frame's passes. Renderer::Impl implements it; the
// target sees nothing else of the renderer. Internal to render/.
#pragma once

#include "render/frame_target.hpp"
#include "render/pipelines.hpp"
#include "render/renderer.hpp"

#include <memory>

namespace render {

// Where the frame's colour image goes after record_scene: read by the composite shader (with
// translucent fragments, or for straight alpha over a see-through background), or copied out as
// it is (already the output: 8-bit sRGB, and straight alpha because everything is opaque).
enum class SceneOutput { Composite, Copy };

// Output flags for the composite pass (glsl/composite.frag, push constant target.w).
inline constexpr std::uint32_t kOutputStraightAlpha = 1u;
inline constexpr std::uint32_t kOutputFormatIsSrgb = 2u;

class FrameRecorder {
 public:
  virtual ~FrameRecorder() = default;

  virtual const VulkanContext& context() const = 0;
  virtual const PipelineLayouts& layouts() const = 0;

  // The images and k-buffer of a frame of `extent`, for the loaded scene (multisampling, depth
  // format, fragment slots per pixel).
  virtual std::unique_ptr<FrameTarget> create_frame_target(vk::Extent2D extent) const = 0;

  // Some object shown is translucent: the frame needs the translucent pass.
  virtual bool any_translucent(const FrameView& view) const = 0;
  // The frame needs the composite pass: translucent fragments to blend, or a background that is
  // not opaque (the opaque image is premultiplied; the output has straight alpha).
  virtual bool needs_composite(const FrameView& view) const = 0;

  // Everything up to the output pass: k-buffer reset (only with translucency), opaque pass,
  // translucent pass, and the barrier that hands the colour image to `output` (SHADER_READ_ONLY
  // for the composite shader, TRANSFER_SRC for a copy).
  virtual void record_scene(const vk::raii::CommandBuffer& cmd, FrameTarget& target, const FrameView& view,
                            bool translucent, SceneOutput output,
                            const vk::raii::QueryPool* timestamps = nullptr) const = 0;
  // The output pass into `framebuffer`: composite, then (optionally) the UI.
  virtual void record_output(const vk::raii::CommandBuffer& cmd, const FrameTarget& target, vk::RenderPass pass,
                             vk::Framebuffer framebuffer, const CompositePipelines& composite,
                             std::uint32_t output_flags, bool translucent, bool with_ui) const = 0;
  // Only the UI, in a pass that keeps the image's contents (a frame copied in).
  virtual void record_ui_pass(const vk::raii::CommandBuffer& cmd, vk::RenderPass pass, vk::Framebuffer framebuffer,
                              vk::Extent2D extent) const = 0;

  // Adds the frame's dropped-fragment count (the frame must have finished).
  virtual void collect_overflow(FrameTarget& target) = 0;
  // The swapchain now has `count` images (the UI backend keeps resources per image).
  virtual void set_ui_image_count(std::uint32_t count) = 0;
};

}  // namespace render
