// A GLSL check run as a compute pipeline: one descriptor set from a binding list, one uint push
// constant (the number of elements), 64 invocations per work group, results read on the host.
#pragma once

#include "render/descriptor_writer.hpp"
#include "render/vulkan_context.hpp"

#include <vulkan/vulkan_raii.hpp>

#include <cstdint>
#include <string_view>

namespace render {

class ComputeCheck {
 public:
  // `shader`: a name in glsl::check_spirv's table; `bindings`: its set 0, which must outlive this.
  ComputeCheck(const VulkanContext& ctx, std::string_view shader, SetBindings bindings);

  // Fills set 0 in binding order (DescriptorWriter); call update(ctx) on it.
  DescriptorWriter writer() const { return DescriptorWriter(bindings_, *set_); }
  // Dispatches `count` elements and makes the shader's writes visible to the host.
  void run(const VulkanContext& ctx, std::uint32_t count) const;

 private:
  SetBindings bindings_;
  vk::raii::DescriptorSetLayout set_layout_;
  vk::raii::PipelineLayout layout_;
  vk::raii::Pipeline pipeline_;
  vk::raii::DescriptorPool pool_;
  vk::raii::DescriptorSet set_;
};

}  // namespace render
