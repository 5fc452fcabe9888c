// Swapchain frames: the same scene recording as offscreen frames, with the output pass drawn into
// the acquired swapchain image, Dear ImGui on top, two frames in flight. Internal to render/.
#pragma once

#include "render/frame_recorder.hpp"

#include <array>

namespace render {

// The swapchain format: 8-bit UNORM with the sRGB colour space when the surface offers it, so
// that the frame's own sRGB encoding (the same as offscreen) is what reaches the screen and Dear
// ImGui's sRGB-authored colours are not encoded twice.
vk::SurfaceFormatKHR choose_surface_format(const VulkanContext& ctx);

// The sRGB format with the same bytes as `unorm` (B8G8R8A8 or R8G8B8A8), or eUndefined.
vk::Format srgb_twin(vk::Format unorm);

class WindowTarget {
 public:
  // vsync: present in FIFO order (else mailbox or immediate where the surface offers them).
  WindowTarget(FrameRecorder& renderer, bool vsync, vk::Extent2D size);
  ~WindowTarget();

  WindowFrameResult draw(const FrameView& view, vk::Extent2D size, const std::filesystem::path* screenshot);
  // A new scene may need a different k-buffer: rebuild the frame target before the next frame.
  void scene_changed() { target_.reset(), rebuild_ = true; }

  vk::RenderPass render_pass() const { return *render_pass_; }
  std::uint32_t image_count() const { return std::uint32_t(images_.size()); }

 private:
  void create_swapchain(vk::Extent2D size);
  void save_screenshot(const std::filesystem::path& path) const;

  static constexpr std::size_t kFramesInFlight = 2;

  FrameRecorder& r_;
  vk::SurfaceFormatKHR format_;
  vk::PresentModeKHR present_mode_ = vk::PresentModeKHR::eFifo;
  bool can_copy_ = false;  // swapchain images can be copied from (screenshots)
  vk::raii::RenderPass render_pass_{nullptr};
  vk::raii::RenderPass ui_pass_{nullptr};  // the UI over a frame copied into the image
  CompositePipelines composite_;
  bool can_copy_in_ = false;  // frames without translucency are copied in (TRANSFER_DST, same bytes)

  vk::raii::SwapchainKHR swapchain_{nullptr};
  vk::Extent2D extent_;
  std::vector<vk::Image> images_;
  std::vector<vk::raii::ImageView> views_;
  std::vector<vk::raii::Framebuffer> framebuffers_;
  std::vector<vk::raii::Semaphore> rendered_;  // per swapchain image: presentation waits on it
  std::unique_ptr<FrameTarget> target_;

  struct InFlight {
    vk::raii::CommandBuffer cmd{nullptr};
    vk::raii::Fence fence{nullptr};
    vk::raii::Semaphore acquired{nullptr};
  };
  std::array<InFlight, kFramesInFlight> frames_;
  std::size_t frame_ = 0;
  Buffer screenshot_buffer_;
  bool rebuild_ = false;
};

}  // namespace render
