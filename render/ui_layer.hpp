// Dear ImGui's Vulkan backend (Debian's imgui 1.86): set up on the window's output render pass
// and drawn at the end of it. The widgets themselves are the app's business. Internal to render/.
#pragma once

#include "render/vulkan_context.hpp"

namespace render {

class UiLayer {
 public:
  UiLayer(const VulkanContext& ctx, vk::RenderPass render_pass, std::uint32_t image_count);
  ~UiLayer();
  UiLayer(const UiLayer&) = delete;
  UiLayer& operator=(const UiLayer&) = delete;

  void set_image_count(std::uint32_t image_count);
  void new_frame() const;
  // Draws ImGui::GetDrawData() (if a frame was rendered) into the current render pass.
  void record(const vk::raii::CommandBuffer& cmd) const;

 private:
  vk::raii::DescriptorPool pool_{nullptr};
};

}  // namespace render
