// A graphics pipeline from the state every pipeline of the renderer shares plus what the caller
// changes: shaders (by their glsl::spirv name), vertex input, culling, multisampling, depth test
// and write, the colour and depth targets (dynamic rendering) or a render pass. The shared state:
// triangle lists, one viewport and scissor (dynamic), filled polygons with counter-clockwise front
// faces (the projection flips y, camera.hpp, which keeps glTF's front faces counter-clockwise in
// framebuffer coordinates), no blending (colours are premultiplied and written as they are; the
// k-buffer does the blending). Internal to render/.
#pragma once

#include "render/vulkan_context.hpp"

#include <vulkan/vulkan_raii.hpp>

#include <span>
#include <string_view>
#include <vector>

namespace render {

// A shader module of the SPIR-V compiled at build time (glsl/CMakeLists.txt), by variant name.
vk::raii::ShaderModule create_shader_module(const VulkanContext& ctx, std::string_view name);

class PipelineBuilder {
 public:
  PipelineBuilder(vk::PipelineLayout layout, std::string_view vertex_shader, std::string_view fragment_shader);

  PipelineBuilder& vertex_input(std::span<const vk::VertexInputBindingDescription> bindings,
                                std::span<const vk::VertexInputAttributeDescription> attributes);
  PipelineBuilder& cull(vk::CullModeFlags mode);
  PipelineBuilder& samples(vk::SampleCountFlagBits samples);
  // Depth test with `compare`; writes depth when `write`.
  PipelineBuilder& depth_test(vk::CompareOp compare, bool write);
  // Dynamic rendering: one colour attachment of `format`, all four channels written.
  PipelineBuilder& colour_target(vk::Format format);
  PipelineBuilder& depth_target(vk::Format format);
  // A classic render pass instead of dynamic rendering, with one colour attachment (written as
  // colour_target's).
  PipelineBuilder& render_pass(vk::RenderPass pass, std::uint32_t subpass = 0);
  // Replaces the default dynamic state (viewport and scissor).
  PipelineBuilder& dynamic_state(std::span<const vk::DynamicState> states);

  vk::raii::Pipeline build(const VulkanContext& ctx) const;

 private:
  vk::PipelineLayout layout_;
  std::string_view vertex_shader_, fragment_shader_;
  std::span<const vk::VertexInputBindingDescription> bindings_;
  std::span<const vk::VertexInputAttributeDescription> attributes_;
  vk::CullModeFlags cull_ = vk::CullModeFlagBits::eNone;
  vk::SampleCountFlagBits samples_ = vk::SampleCountFlagBits::e1;
  bool depth_test_ = false, depth_write_ = false;
  vk::CompareOp depth_compare_ = vk::CompareOp::eAlways;
  vk::Format colour_format_ = vk::Format::eUndefined;  // dynamic rendering; undefined: no colour attachment
  vk::Format depth_format_ = vk::Format::eUndefined;
  vk::RenderPass render_pass_;
  std::uint32_t subpass_ = 0;
  std::vector<vk::DynamicState> dynamic_state_{vk::DynamicState::eViewport, vk::DynamicState::eScissor};
};

}  // namespace render
