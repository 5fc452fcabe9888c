#include "render/frame_target.hpp"

#include <algorithm>
#include <array>

namespace render {

FrameTarget::FrameTarget(const VulkanContext& ctx, const PipelineLayouts& layouts, vk::Extent2D ext,
                         vk::SampleCountFlagBits s, vk::Format depth_format, std::uint32_t layers)
    : extent(ext), samples(s) {
  using U = vk::ImageUsageFlagBits;
  const auto depth_aspect = vk::ImageAspectFlagBits::eDepth;
  if (multisampled()) {
    color_ms =
        create_image(ctx, {ext, layouts.scene_color_format, U::eColorAttachment | U::eTransientAttachment, 1, s});
    depth_ms = create_image(
        ctx, {ext, depth_format, U::eDepthStencilAttachment | U::eTransientAttachment, 1, s, depth_aspect});
  }
  color = create_image(ctx, {ext, layouts.scene_color_format, U::eColorAttachment | U::eSampled | U::eTransferSrc});
  depth = create_image(
      ctx, {ext, depth_format, U::eDepthStencilAttachment | U::eSampled, 1, vk::SampleCountFlagBits::e1, depth_aspect});

  // Each fragment slot is 3 words; stay inside the largest storage buffer the device can bind.
  const vk::DeviceSize pixels = vk::DeviceSize(ext.width) * ext.height;
  const vk::DeviceSize slot_bytes = 3 * sizeof(std::uint32_t);
  const vk::DeviceSize max_range = ctx.properties.limits.maxStorageBufferRange;
  oit_layers = std::uint32_t(std::clamp<vk::DeviceSize>(
      std::min<vk::DeviceSize>(layers, max_range / (pixels * slot_bytes)), 1, kMaxOitLayers));
  oit_counts = create_buffer(ctx, pixels * sizeof(std::uint32_t),
                             vk::BufferUsageFlagBits::eStorageBuffer | vk::BufferUsageFlagBits::eTransferDst, false);
  oit_fragments = create_buffer(ctx, pixels * oit_layers * slot_bytes, vk::BufferUsageFlagBits::eStorageBuffer, false);
  oit_overflow = create_buffer(ctx, sizeof(std::uint32_t),
                               vk::BufferUsageFlagBits::eStorageBuffer | vk::BufferUsageFlagBits::eTransferDst, true);

  const auto clamp = vk::SamplerAddressMode::eClampToEdge;
  nearest = vk::raii::Sampler(ctx.device, vk::SamplerCreateInfo{.magFilter = vk::Filter::eNearest,
                                                                .minFilter = vk::Filter::eNearest,
                                                                .mipmapMode = vk::SamplerMipmapMode::eNearest,
                                                                .addressModeU = clamp,
                                                                .addressModeV = clamp,
                                                                .addressModeW = clamp});

  const std::array<vk::DescriptorPoolSize, 2> sizes = {
      vk::DescriptorPoolSize{.type = vk::DescriptorType::eStorageBuffer, .descriptorCount = 5},
      vk::DescriptorPoolSize{.type = vk::DescriptorType::eCombinedImageSampler, .descriptorCount = 2}};
  pool = vk::raii::DescriptorPool(
      ctx.device, vk::DescriptorPoolCreateInfo{.flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
                                               .maxSets = 2,
                                               .poolSizeCount = std::uint32_t(sizes.size()),
                                               .pPoolSizes = sizes.data()});
  const std::array<vk::DescriptorSetLayout, 2> set_layouts = {*layouts.frame, *layouts.composite_set};
  vk::raii::DescriptorSets sets(ctx.device,
                                vk::DescriptorSetAllocateInfo{.descriptorPool = *pool,
                                                              .descriptorSetCount = std::uint32_t(set_layouts.size()),
                                                              .pSetLayouts = set_layouts.data()});
  frame_set = std::move(sets[0]);
  composite_set = std::move(sets[1]);

  const vk::DescriptorBufferInfo counts{.buffer = *oit_counts.buffer, .offset = 0, .range = VK_WHOLE_SIZE};
  const vk::DescriptorBufferInfo fragments{.buffer = *oit_fragments.buffer, .offset = 0, .range = VK_WHOLE_SIZE};
  const vk::DescriptorBufferInfo overflow{.buffer = *oit_overflow.buffer, .offset = 0, .range = VK_WHOLE_SIZE};
  const vk::DescriptorImageInfo opaque{
      .sampler = *nearest, .imageView = *color.view, .imageLayout = vk::ImageLayout::eShaderReadOnlyOptimal};
  const vk::DescriptorImageInfo opaque_depth{
      .sampler = *nearest, .imageView = *depth.view, .imageLayout = vk::ImageLayout::eDepthStencilReadOnlyOptimal};
  const auto storage = vk::DescriptorType::eStorageBuffer;
  const auto sampled = vk::DescriptorType::eCombinedImageSampler;
  auto buffer_write = [&](vk::DescriptorSet set, std::uint32_t binding, const vk::DescriptorBufferInfo& info) {
    return vk::WriteDescriptorSet{
        .dstSet = set, .dstBinding = binding, .descriptorCount = 1, .descriptorType = storage, .pBufferInfo = &info};
  };
  auto image_write = [&](vk::DescriptorSet set, std::uint32_t binding, const vk::DescriptorImageInfo& info) {
    return vk::WriteDescriptorSet{
        .dstSet = set, .dstBinding = binding, .descriptorCount = 1, .descriptorType = sampled, .pImageInfo = &info};
  };
  const std::array<vk::WriteDescriptorSet, 7> writes = {
      buffer_write(*frame_set, 0, counts),       buffer_write(*frame_set, 1, fragments),
      buffer_write(*frame_set, 2, overflow),     image_write(*frame_set, 3, opaque_depth),
      image_write(*composite_set, 0, opaque),    buffer_write(*composite_set, 1, counts),
      buffer_write(*composite_set, 2, fragments)};
  ctx.device.updateDescriptorSets(writes, {});
}

OffscreenOutput::OffscreenOutput(const VulkanContext& ctx, vk::Extent2D extent, const vk::raii::RenderPass& pass) {
  image = create_image(ctx, {extent, vk::Format::eR8G8B8A8Unorm,
                             vk::ImageUsageFlagBits::eColorAttachment | vk::ImageUsageFlagBits::eTransferSrc});
  const vk::ImageView view = *image.view;
  framebuffer = vk::raii::Framebuffer(ctx.device, vk::FramebufferCreateInfo{.renderPass = *pass,
                                                                            .attachmentCount = 1,
                                                                            .pAttachments = &view,
                                                                            .width = extent.width,
                                                                            .height = extent.height,
                                                                            .layers = 1});
  readback =
      create_buffer(ctx, vk::DeviceSize(extent.width) * extent.height * 4, vk::BufferUsageFlagBits::eTransferDst, true);
}

}  // namespace render
