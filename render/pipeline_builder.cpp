#include "render/pipeline_builder.hpp"

#include "glsl/spirv.hpp"

#include <array>

namespace render {

vk::raii::ShaderModule create_shader_module(const VulkanContext& ctx, std::string_view name) {
  const std::span<const std::uint32_t> words = glsl::spirv(name);
  return vk::raii::ShaderModule(
      ctx.device, vk::ShaderModuleCreateInfo{.codeSize = words.size() * sizeof(std::uint32_t), .pCode = words.data()});
}

PipelineBuilder::PipelineBuilder(vk::PipelineLayout layout, std::string_view vertex_shader,
                                 std::string_view fragment_shader)
    : layout_(layout), vertex_shader_(vertex_shader), fragment_shader_(fragment_shader) {}

PipelineBuilder& PipelineBuilder::vertex_input(std::span<const vk::VertexInputBindingDescription> bindings,
                                               std::span<const vk::VertexInputAttributeDescription> attributes) {
  bindings_ = bindings;
  attributes_ = attributes;
  return *this;
}

PipelineBuilder& PipelineBuilder::cull(vk::CullModeFlags mode) {
  cull_ = mode;
  return *this;
}

PipelineBuilder& PipelineBuilder::samples(vk::SampleCountFlagBits samples) {
  samples_ = samples;
  return *this;
}

PipelineBuilder& PipelineBuilder::depth_test(vk::CompareOp compare, bool write) {
  depth_test_ = true;
  depth_compare_ = compare;
  depth_write_ = write;
  return *this;
}

PipelineBuilder& PipelineBuilder::colour_target(vk::Format format) {
  colour_format_ = format;
  return *this;
}

PipelineBuilder& PipelineBuilder::depth_target(vk::Format format) {
  depth_format_ = format;
  return *this;
}

PipelineBuilder& PipelineBuilder::render_pass(vk::RenderPass pass, std::uint32_t subpass) {
  render_pass_ = pass;
  subpass_ = subpass;
  return *this;
}

PipelineBuilder& PipelineBuilder::dynamic_state(std::span<const vk::DynamicState> states) {
  dynamic_state_.assign(states.begin(), states.end());
  return *this;
}

vk::raii::Pipeline PipelineBuilder::build(const VulkanContext& ctx) const {
  const vk::raii::ShaderModule vertex = create_shader_module(ctx, vertex_shader_);
  const vk::raii::ShaderModule fragment = create_shader_module(ctx, fragment_shader_);
  const std::array<vk::PipelineShaderStageCreateInfo, 2> stages = {
      vk::PipelineShaderStageCreateInfo{.stage = vk::ShaderStageFlagBits::eVertex, .module = *vertex, .pName = "main"},
      vk::PipelineShaderStageCreateInfo{
          .stage = vk::ShaderStageFlagBits::eFragment, .module = *fragment, .pName = "main"}};
  const vk::PipelineVertexInputStateCreateInfo vertex_input{
      .vertexBindingDescriptionCount = std::uint32_t(bindings_.size()),
      .pVertexBindingDescriptions = bindings_.data(),
      .vertexAttributeDescriptionCount = std::uint32_t(attributes_.size()),
      .pVertexAttributeDescriptions = attributes_.data()};
  const vk::PipelineInputAssemblyStateCreateInfo assembly{.topology = vk::PrimitiveTopology::eTriangleList};
  const vk::PipelineViewportStateCreateInfo viewport{.viewportCount = 1, .scissorCount = 1};
  const vk::PipelineRasterizationStateCreateInfo raster{.polygonMode = vk::PolygonMode::eFill,
                                                        .cullMode = cull_,
                                                        .frontFace = vk::FrontFace::eCounterClockwise,
                                                        .lineWidth = 1.0f};
  const vk::PipelineMultisampleStateCreateInfo multisample{.rasterizationSamples = samples_};
  const vk::PipelineDepthStencilStateCreateInfo depth{
      .depthTestEnable = depth_test_, .depthWriteEnable = depth_write_, .depthCompareOp = depth_compare_};
  const bool dynamic_rendering = !render_pass_;
  const bool has_colour = !dynamic_rendering || colour_format_ != vk::Format::eUndefined;
  const vk::PipelineColorBlendAttachmentState blend{
      .colorWriteMask = vk::ColorComponentFlagBits::eR | vk::ColorComponentFlagBits::eG |
                        vk::ColorComponentFlagBits::eB | vk::ColorComponentFlagBits::eA};
  const vk::PipelineColorBlendStateCreateInfo blending{.logicOp = vk::LogicOp::eCopy,
                                                       .attachmentCount = has_colour ? 1u : 0u,
                                                       .pAttachments = has_colour ? &blend : nullptr};
  const vk::PipelineDynamicStateCreateInfo dynamic{.dynamicStateCount = std::uint32_t(dynamic_state_.size()),
                                                   .pDynamicStates = dynamic_state_.data()};
  const vk::PipelineRenderingCreateInfo rendering{
      .colorAttachmentCount = colour_format_ != vk::Format::eUndefined ? 1u : 0u,
      .pColorAttachmentFormats = &colour_format_,
      .depthAttachmentFormat = depth_format_};
  // Dynamic rendering always takes a depth state (disabled when the pipeline has no depth test);
  // the output render pass has no depth attachment and takes none.
  const bool has_depth = dynamic_rendering || depth_test_;
  const vk::GraphicsPipelineCreateInfo info{.pNext = dynamic_rendering ? &rendering : nullptr,
                                            .stageCount = std::uint32_t(stages.size()),
                                            .pStages = stages.data(),
                                            .pVertexInputState = &vertex_input,
                                            .pInputAssemblyState = &assembly,
                                            .pViewportState = &viewport,
                                            .pRasterizationState = &raster,
                                            .pMultisampleState = &multisample,
                                            .pDepthStencilState = has_depth ? &depth : nullptr,
                                            .pColorBlendState = &blending,
                                            .pDynamicState = &dynamic,
                                            .layout = layout_,
                                            .renderPass = render_pass_,
                                            .subpass = subpass_};
  return vk::raii::Pipeline(ctx.device, nullptr, info);
}

}  // namespace render
