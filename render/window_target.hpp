// Swapchain frames: the same scene recording as offscreen frames, with the output pass drawn into
// the acquired swapchain image, Dear ImGui on top, two frames in flight. Internal to render/.
#pragma once

#include "render/renderer_impl.hpp"

namespace render {

class WindowTarget {
 public:
  WindowTarget(Renderer::Impl& renderer, vk::Extent2D size);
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

  Renderer::Impl& r_;
  vk::SurfaceFormatKHR format_;
  vk::PresentModeKHR present_mode_ = vk::PresentModeKHR::eFifo;
  bool can_copy_ = false;  // swapchain images can be copied from (screenshots)
  vk::raii::RenderPass render_pass_{nullptr};
  CompositePipelines composite_;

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
