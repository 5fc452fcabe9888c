#include "render/ui_layer.hpp"

#include <imgui.h>
#include <backends/imgui_impl_vulkan.h>

#include <array>
#include <cstdio>
#include <stdexcept>

namespace render {
namespace {

void check_vk_result(VkResult result) {
  if (result != VK_SUCCESS) std::fprintf(stderr, "viewer: ImGui Vulkan backend: VkResult %d\n", int(result));
}

}  // namespace

UiLayer::UiLayer(const VulkanContext& ctx, vk::RenderPass render_pass, std::uint32_t image_count) {
  if (!ImGui::GetCurrentContext()) throw std::logic_error("UiLayer needs an ImGui context");
  // The backend allocates one combined-image-sampler set (the font); leave room for a few more.
  const vk::DescriptorPoolSize size{.type = vk::DescriptorType::eCombinedImageSampler, .descriptorCount = 16};
  pool_ = vk::raii::DescriptorPool(
      ctx.device, vk::DescriptorPoolCreateInfo{.flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
                                               .maxSets = 16,
                                               .poolSizeCount = 1,
                                               .pPoolSizes = &size});

  ImGui_ImplVulkan_InitInfo info{};
  info.Instance = static_cast<VkInstance>(*ctx.instance);
  info.PhysicalDevice = static_cast<VkPhysicalDevice>(*ctx.physical);
  info.Device = static_cast<VkDevice>(*ctx.device);
  info.QueueFamily = ctx.queue_family;
  info.Queue = static_cast<VkQueue>(*ctx.queue);
  info.PipelineCache = VK_NULL_HANDLE;
  info.DescriptorPool = static_cast<VkDescriptorPool>(*pool_);
  info.Subpass = 0;
  info.MinImageCount = std::max(image_count, 2u);
  info.ImageCount = std::max(image_count, 2u);
  info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  info.CheckVkResultFn = &check_vk_result;
  if (!ImGui_ImplVulkan_Init(&info, static_cast<VkRenderPass>(render_pass)))
    throw std::runtime_error("cannot start the ImGui Vulkan backend");
  ctx.run_once([](const vk::raii::CommandBuffer& cmd) {
    ImGui_ImplVulkan_CreateFontsTexture(static_cast<VkCommandBuffer>(*cmd));
  });
  ImGui_ImplVulkan_DestroyFontUploadObjects();
}

UiLayer::~UiLayer() { ImGui_ImplVulkan_Shutdown(); }

void UiLayer::set_image_count(std::uint32_t image_count) {
  ImGui_ImplVulkan_SetMinImageCount(std::max(image_count, 2u));
}

void UiLayer::new_frame() const { ImGui_ImplVulkan_NewFrame(); }

void UiLayer::record(const vk::raii::CommandBuffer& cmd) const {
  ImDrawData* data = ImGui::GetDrawData();
  if (data && data->CmdListsCount > 0) ImGui_ImplVulkan_RenderDrawData(data, static_cast<VkCommandBuffer>(*cmd));
}

}  // namespace render
