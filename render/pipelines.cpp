#include "render/pipelines.hpp"

#include "render/gltf_model.hpp"
#include "render/pipeline_builder.hpp"

#include <array>

namespace render {
namespace {

const std::array<vk::DynamicState, 3> kMeshDynamicState = {vk::DynamicState::eViewport, vk::DynamicState::eScissor,
                                                           vk::DynamicState::eCullMode};

template <std::size_t N>
vk::raii::PipelineLayout pipeline_layout(const VulkanContext& ctx, const std::array<vk::DescriptorSetLayout, N>& sets,
                                         const vk::PushConstantRange& push) {
  return vk::raii::PipelineLayout(ctx.device, vk::PipelineLayoutCreateInfo{.setLayoutCount = std::uint32_t(N),
                                                                           .pSetLayouts = sets.data(),
                                                                           .pushConstantRangeCount = 1,
                                                                           .pPushConstantRanges = &push});
}

}  // namespace

vk::raii::Pipeline create_composite_pipeline(const VulkanContext& ctx, const PipelineLayouts& layouts,
                                             const vk::raii::RenderPass& render_pass, std::string_view fragment);

PipelineLayouts create_pipeline_layouts(const VulkanContext& ctx, vk::Format scene_color_format) {
  PipelineLayouts l;
  l.scene_color_format = scene_color_format;
  l.frame = create_set_layout(ctx, set_bindings::kFrame);
  l.material = create_set_layout(ctx, set_bindings::kMaterial);
  l.mesh = create_mesh_layout(ctx, l, *l.material);
  l.composite_set = create_set_layout(ctx, set_bindings::kComposite);
  l.composite = pipeline_layout<1>(
      ctx, {*l.composite_set},
      {.stageFlags = vk::ShaderStageFlagBits::eFragment, .offset = 0, .size = sizeof(CompositePush)});
  return l;
}

vk::raii::PipelineLayout create_mesh_layout(const VulkanContext& ctx, const PipelineLayouts& layouts,
                                            vk::DescriptorSetLayout material) {
  return pipeline_layout<2>(ctx, {*layouts.frame, material},
                            {.stageFlags = kMeshPushStages, .offset = 0, .size = sizeof(MeshPush)});
}

MeshPipelines create_mesh_pipelines(const VulkanContext& ctx, const PipelineLayouts& layouts,
                                    const MeshPipelineDesc& desc) {
  const std::array<vk::VertexInputBindingDescription, 1> binding = {vk::VertexInputBindingDescription{
      .binding = 0, .stride = sizeof(Vertex), .inputRate = vk::VertexInputRate::eVertex}};
  // Only the attributes the vertex shader reads (a declared but unread attribute is a warning).
  const std::array<vk::VertexInputAttributeDescription, 3> attributes = {
      vk::VertexInputAttributeDescription{
          .location = 0, .binding = 0, .format = vk::Format::eR32G32B32Sfloat, .offset = offsetof(Vertex, position)},
      vk::VertexInputAttributeDescription{
          .location = 1, .binding = 0, .format = vk::Format::eR32G32Sfloat, .offset = offsetof(Vertex, uv)},
      vk::VertexInputAttributeDescription{
          .location = 2, .binding = 0, .format = vk::Format::eR32G32B32Sfloat, .offset = offsetof(Vertex, normal)}};
  const vk::PipelineLayout layout = desc.layout ? desc.layout : *layouts.mesh;
  // What both passes share; the cull mode is dynamic (per material), back faces by default.
  auto mesh = [&](std::string_view fragment) {
    return PipelineBuilder(layout, desc.vertex, fragment)
        .vertex_input(binding, std::span(attributes).first(desc.normals ? 3 : 2))
        .cull(vk::CullModeFlagBits::eBack)
        .dynamic_state(kMeshDynamicState);
  };
  MeshPipelines out;
  // Opaque pass: multisampled colour and depth, depth tested and written.
  out.opaque = mesh(desc.fragment_opaque)
                   .samples(desc.samples)
                   .depth_test(vk::CompareOp::eLess, true)
                   .colour_target(layouts.scene_color_format)
                   .depth_target(desc.depth_format)
                   .build(ctx);
  // Translucent pass: single-sampled, no attachments; the shader tests the opaque depth itself.
  if (!desc.fragment_translucent.empty()) out.translucent = mesh(desc.fragment_translucent).build(ctx);
  return out;
}

vk::raii::RenderPass create_output_render_pass(const VulkanContext& ctx, vk::Format format,
                                               vk::ImageLayout final_layout, bool keep_contents) {
  const vk::AttachmentDescription attachment{
      .format = format,
      .samples = vk::SampleCountFlagBits::e1,
      .loadOp = keep_contents ? vk::AttachmentLoadOp::eLoad : vk::AttachmentLoadOp::eDontCare,
      .storeOp = vk::AttachmentStoreOp::eStore,
      .stencilLoadOp = vk::AttachmentLoadOp::eDontCare,
      .stencilStoreOp = vk::AttachmentStoreOp::eDontCare,
      .initialLayout = keep_contents ? vk::ImageLayout::eColorAttachmentOptimal : vk::ImageLayout::eUndefined,
      .finalLayout = final_layout};
  const vk::AttachmentReference ref{.attachment = 0, .layout = vk::ImageLayout::eColorAttachmentOptimal};
  const vk::SubpassDescription subpass{
      .pipelineBindPoint = vk::PipelineBindPoint::eGraphics, .colorAttachmentCount = 1, .pColorAttachments = &ref};
  const std::array<vk::SubpassDependency, 2> dependencies = {
      // The previous use of the image (a copy out or in, or presentation through the acquire
      // semaphore, which waits at colour output) finishes before this pass reads or writes it.
      vk::SubpassDependency{
          .srcSubpass = VK_SUBPASS_EXTERNAL,
          .dstSubpass = 0,
          .srcStageMask = vk::PipelineStageFlagBits::eColorAttachmentOutput | vk::PipelineStageFlagBits::eTransfer,
          .dstStageMask = vk::PipelineStageFlagBits::eColorAttachmentOutput,
          .srcAccessMask = vk::AccessFlagBits::eTransferRead | vk::AccessFlagBits::eTransferWrite,
          .dstAccessMask = vk::AccessFlagBits::eColorAttachmentRead | vk::AccessFlagBits::eColorAttachmentWrite},
      // A copy of the finished image (offscreen readback, screenshots) waits for the pass.
      vk::SubpassDependency{.srcSubpass = 0,
                            .dstSubpass = VK_SUBPASS_EXTERNAL,
                            .srcStageMask = vk::PipelineStageFlagBits::eColorAttachmentOutput,
                            .dstStageMask = vk::PipelineStageFlagBits::eTransfer,
                            .srcAccessMask = vk::AccessFlagBits::eColorAttachmentWrite,
                            .dstAccessMask = vk::AccessFlagBits::eTransferRead}};
  return vk::raii::RenderPass(ctx.device,
                              vk::RenderPassCreateInfo{.attachmentCount = 1,
                                                       .pAttachments = &attachment,
                                                       .subpassCount = 1,
                                                       .pSubpasses = &subpass,
                                                       .dependencyCount = std::uint32_t(dependencies.size()),
                                                       .pDependencies = dependencies.data()});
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
  // A full-screen triangle made in the vertex shader: no vertex input, no culling.
  return PipelineBuilder(*layouts.composite, "composite.vert", fragment).render_pass(*render_pass).build(ctx);
}

}  // namespace render
