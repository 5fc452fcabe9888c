#include "renderer_hooks.hpp"

#include "render/renderer_impl.hpp"

namespace render {

void RendererTestHooks::provoke_validation_message(Renderer& renderer) {
  // samplerAnisotropy was not enabled at device creation, so anisotropyEnable = VK_TRUE is
  // invalid usage (VUID-VkSamplerCreateInfo-anisotropyEnable-01070); drivers accept it harmlessly.
  const vk::SamplerCreateInfo info{.anisotropyEnable = VK_TRUE, .maxAnisotropy = 2.0f};
  const vk::raii::Sampler sampler(renderer.impl_->context().device, info);
}

}  // namespace render
