#include "render/pipelines.hpp"

#include "glsl/spirv.hpp"
#include "render/gltf_model.hpp"

#include <array>

namespace render {
namespace {

vk::raii::ShaderModule shader(const VulkanContext& ctx, std::string_view name) {
  const std::span<const std::uint32_t> words = glsl::spirv(name);
  return vk::raii::ShaderModule(ctx.device,
                                vk::ShaderModuleCreateInfo({}, words.size() * sizeof(std::uint32_t), words.data()));
}

const std::array<vk::DynamicState, 3> kMeshDynamicState = {vk::DynamicState::eViewport, vk::DynamicState::eScissor,
                                                           vk::DynamicState::eCullMode};
const std::array<vk::DynamicState, 2> kFullscreenDynamicState = {vk::DynamicState::eViewport,
                                                                 vk::DynamicState::eScissor};

}  // namespace

vk::raii::Pipeline create_composite_pipeline(const VulkanContext& ctx, const PipelineLayouts& layouts,
                                             const vk::raii::RenderPass& render_pass, std::string_view fragment);

PipelineLayouts create_pipeline_layouts(const VulkanContext& ctx, vk::Format scene_color_format) {
  PipelineLayouts l;
  l.scene_color_format = scene_color_format;
  const auto frag = vk::ShaderStageFlagBits::eFragment;
  const std::array<vk::DescriptorSetLayoutBinding, 4> frame = {
      vk::DescriptorSetLayoutBinding(0, vk::DescriptorType::eStorageBuffer, 1, frag),
      vk::DescriptorSetLayoutBinding(1, vk::DescriptorType::eStorageBuffer, 1, frag),
      vk::DescriptorSetLayoutBinding(2, vk::DescriptorType::eStorageBuffer, 1, frag),
      vk::DescriptorSetLayoutBinding(3, vk::DescriptorType::eCombinedImageSampler, 1, frag)};
  l.frame = vk::raii::DescriptorSetLayout(ctx.device, vk::DescriptorSetLayoutCreateInfo({}, frame));
  const std::array<vk::DescriptorSetLayoutBinding, 2> material = {
      vk::DescriptorSetLayoutBinding(0, vk::DescriptorType::eCombinedImageSampler, 1, frag),
      vk::DescriptorSetLayoutBinding(1, vk::DescriptorType::eCombinedImageSampler, 1, frag)};
  l.material = vk::raii::DescriptorSetLayout(ctx.device, vk::DescriptorSetLayoutCreateInfo({}, material));
  const std::array<vk::DescriptorSetLayout, 2> mesh_sets = {*l.frame, *l.material};
  const vk::PushConstantRange mesh_push(vk::ShaderStageFlagBits::eVertex | frag, 0, sizeof(MeshPush));
  l.mesh = vk::raii::PipelineLayout(ctx.device, vk::PipelineLayoutCreateInfo({}, mesh_sets, mesh_push));

  const std::array<vk::DescriptorSetLayoutBinding, 3> composite = {
      vk::DescriptorSetLayoutBinding(0, vk::DescriptorType::eCombinedImageSampler, 1, frag),
      vk::DescriptorSetLayoutBinding(1, vk::DescriptorType::eStorageBuffer, 1, frag),
      vk::DescriptorSetLayoutBinding(2, vk::DescriptorType::eStorageBuffer, 1, frag)};
  l.composite_set = vk::raii::DescriptorSetLayout(ctx.device, vk::DescriptorSetLayoutCreateInfo({}, composite));
  const vk::DescriptorSetLayout composite_sets = *l.composite_set;
  const vk::PushConstantRange composite_push(frag, 0, sizeof(CompositePush));
  l.composite = vk::raii::PipelineLayout(ctx.device, vk::PipelineLayoutCreateInfo({}, composite_sets, composite_push));
  return l;
}

MeshPipelines create_mesh_pipelines(const VulkanContext& ctx, const PipelineLayouts& layouts,
                                    const MeshPipelineDesc& desc) {
  const vk::raii::ShaderModule vert = shader(ctx, desc.vertex);
  const vk::VertexInputBindingDescription binding(0, sizeof(Vertex), vk::VertexInputRate::eVertex);
  // Only the attributes the vertex shader reads (a declared but unread attribute is a warning).
  const std::array<vk::VertexInputAttributeDescription, 3> attributes = {
      vk::VertexInputAttributeDescription(0, 0, vk::Format::eR32G32B32Sfloat, offsetof(Vertex, position)),
      vk::VertexInputAttributeDescription(1, 0, vk::Format::eR32G32Sfloat, offsetof(Vertex, uv)),
      vk::VertexInputAttributeDescription(2, 0, vk::Format::eR32G32B32Sfloat, offsetof(Vertex, normal))};
  vk::PipelineVertexInputStateCreateInfo vertex_input({}, binding, attributes);
  vertex_input.vertexAttributeDescriptionCount = desc.normals ? 3u : 2u;
  const vk::PipelineLayout layout = desc.layout ? desc.layout : *layouts.mesh;
  const vk::PipelineInputAssemblyStateCreateInfo assembly({}, vk::PrimitiveTopology::eTriangleList);
  const vk::PipelineViewportStateCreateInfo viewport({}, 1, nullptr, 1, nullptr);
  // The projection flips y (camera.hpp), which keeps glTF's counter-clockwise front faces
  // counter-clockwise in Vulkan's framebuffer coordinates.
  const vk::PipelineRasterizationStateCreateInfo raster({}, VK_FALSE, VK_FALSE, vk::PolygonMode::eFill,
                                                        vk::CullModeFlagBits::eBack, vk::FrontFace::eCounterClockwise,
                                                        VK_FALSE, 0, 0, 0, 1.0f);
  const vk::PipelineDynamicStateCreateInfo dynamic({}, kMeshDynamicState);

  MeshPipelines out;
  {  // Opaque pass.
    const vk::raii::ShaderModule frag = shader(ctx, desc.fragment_opaque);
    const std::array<vk::PipelineShaderStageCreateInfo, 2> stages = {
        vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eVertex, *vert, "main"),
        vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eFragment, *frag, "main")};
    const vk::PipelineMultisampleStateCreateInfo multisample({}, desc.samples);
    const vk::PipelineDepthStencilStateCreateInfo depth({}, VK_TRUE, VK_TRUE, vk::CompareOp::eLess);
    vk::PipelineColorBlendAttachmentState blend;
    blend.colorWriteMask = vk::ColorComponentFlagBits::eR | vk::ColorComponentFlagBits::eG |
                           vk::ColorComponentFlagBits::eB | vk::ColorComponentFlagBits::eA;
    const vk::PipelineColorBlendStateCreateInfo blending({}, VK_FALSE, vk::LogicOp::eCopy, blend);
    const vk::Format color = layouts.scene_color_format;
    vk::PipelineRenderingCreateInfo rendering(0, color, desc.depth_format);
    vk::GraphicsPipelineCreateInfo info({}, stages, &vertex_input, &assembly, nullptr, &viewport, &raster, &multisample,
                                        &depth, &blending, &dynamic, layout);
    info.pNext = &rendering;
    out.opaque = vk::raii::Pipeline(ctx.device, nullptr, info);
  }
  if (!desc.fragment_translucent
           .empty()) {  // Translucent pass: no attachments; the shader tests the opaque depth itself.
    const vk::raii::ShaderModule frag = shader(ctx, desc.fragment_translucent);
    const std::array<vk::PipelineShaderStageCreateInfo, 2> stages = {
        vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eVertex, *vert, "main"),
        vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eFragment, *frag, "main")};
    const vk::PipelineMultisampleStateCreateInfo multisample({}, vk::SampleCountFlagBits::e1);
    const vk::PipelineDepthStencilStateCreateInfo depth({}, VK_FALSE, VK_FALSE, vk::CompareOp::eAlways);
    const vk::PipelineColorBlendStateCreateInfo blending({}, VK_FALSE, vk::LogicOp::eCopy, {});
    vk::PipelineRenderingCreateInfo rendering(0, {}, vk::Format::eUndefined);
    vk::GraphicsPipelineCreateInfo info({}, stages, &vertex_input, &assembly, nullptr, &viewport, &raster, &multisample,
                                        &depth, &blending, &dynamic, layout);
    info.pNext = &rendering;
    out.translucent = vk::raii::Pipeline(ctx.device, nullptr, info);
  }
  return out;
}

vk::raii::RenderPass create_output_render_pass(const VulkanContext& ctx, vk::Format format,
                                               vk::ImageLayout final_layout, bool keep_contents) {
  const vk::AttachmentDescription attachment(
      {}, format, vk::SampleCountFlagBits::e1,
      keep_contents ? vk::AttachmentLoadOp::eLoad : vk::AttachmentLoadOp::eDontCare, vk::AttachmentStoreOp::eStore,
      vk::AttachmentLoadOp::eDontCare, vk::AttachmentStoreOp::eDontCare,
      keep_contents ? vk::ImageLayout::eColorAttachmentOptimal : vk::ImageLayout::eUndefined, final_layout);
  const vk::AttachmentReference ref(0, vk::ImageLayout::eColorAttachmentOptimal);
  const vk::SubpassDescription subpass({}, vk::PipelineBindPoint::eGraphics, {}, ref);
  const std::array<vk::SubpassDependency, 2> dependencies = {
      // The previous use of the image (a copy out or in, or presentation through the acquire
      // semaphore, which waits at colour output) finishes before this pass reads or writes it.
      vk::SubpassDependency(VK_SUBPASS_EXTERNAL, 0,
                            vk::PipelineStageFlagBits::eColorAttachmentOutput | vk::PipelineStageFlagBits::eTransfer,
                            vk::PipelineStageFlagBits::eColorAttachmentOutput,
                            vk::AccessFlagBits::eTransferRead | vk::AccessFlagBits::eTransferWrite,
                            vk::AccessFlagBits::eColorAttachmentRead | vk::AccessFlagBits::eColorAttachmentWrite),
      // A copy of the finished image (offscreen readback, screenshots) waits for the pass.
      vk::SubpassDependency(0, VK_SUBPASS_EXTERNAL, vk::PipelineStageFlagBits::eColorAttachmentOutput,
                            vk::PipelineStageFlagBits::eTransfer, vk::AccessFlagBits::eColorAttachmentWrite,
                            vk::AccessFlagBits::eTransferRead)};
  return vk::raii::RenderPass(ctx.device, vk::RenderPassCreateInfo({}, attachment, subpass, dependencies));
}

CompositePipelines create_composite_pipelines(const VulkanContext& ctx, const PipelineLayouts& layouts,
                                              const vk::raii::RenderPass& render_pass) {
  CompositePipelines out;
  out.opaque = create_composite_pipeline(ctx, layouts, render_pass, "composite_opaque.frag");
  out.translucent = create_composite_pipeline(ctx, layouts, render_pass, "composite_translucent.frag");
  return out;
}

vk::raii::Pipeline create_composite_pipeline(const VulkanContext& ctx, const PipelineLayouts& layouts,
                                             const vk::raii::RenderPass& render_pass, std::string_view fragment) {
  const vk::raii::ShaderModule vert = shader(ctx, "composite.vert");
  const vk::raii::ShaderModule frag = shader(ctx, fragment);
  const std::array<vk::PipelineShaderStageCreateInfo, 2> stages = {
      vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eVertex, *vert, "main"),
      vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eFragment, *frag, "main")};
  const vk::PipelineVertexInputStateCreateInfo vertex_input;
  const vk::PipelineInputAssemblyStateCreateInfo assembly({}, vk::PrimitiveTopology::eTriangleList);
  const vk::PipelineViewportStateCreateInfo viewport({}, 1, nullptr, 1, nullptr);
  const vk::PipelineRasterizationStateCreateInfo raster({}, VK_FALSE, VK_FALSE, vk::PolygonMode::eFill,
                                                        vk::CullModeFlagBits::eNone, vk::FrontFace::eCounterClockwise,
                                                        VK_FALSE, 0, 0, 0, 1.0f);
  const vk::PipelineMultisampleStateCreateInfo multisample({}, vk::SampleCountFlagBits::e1);
  vk::PipelineColorBlendAttachmentState blend;
  blend.colorWriteMask = vk::ColorComponentFlagBits::eR | vk::ColorComponentFlagBits::eG |
                         vk::ColorComponentFlagBits::eB | vk::ColorComponentFlagBits::eA;
  const vk::PipelineColorBlendStateCreateInfo blending({}, VK_FALSE, vk::LogicOp::eCopy, blend);
  const vk::PipelineDynamicStateCreateInfo dynamic({}, kFullscreenDynamicState);
  const vk::GraphicsPipelineCreateInfo info({}, stages, &vertex_input, &assembly, nullptr, &viewport, &raster,
                                            &multisample, nullptr, &blending, &dynamic, *layouts.composite,
                                            *render_pass, 0);
  return vk::raii::Pipeline(ctx.device, nullptr, info);
}

}  // namespace render
