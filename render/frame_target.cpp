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

  vk::SamplerCreateInfo nearest_info({}, vk::Filter::eNearest, vk::Filter::eNearest, vk::SamplerMipmapMode::eNearest,
                                     vk::SamplerAddressMode::eClampToEdge, vk::SamplerAddressMode::eClampToEdge,
                                     vk::SamplerAddressMode::eClampToEdge);
  nearest = vk::raii::Sampler(ctx.device, nearest_info);

  const std::array<vk::DescriptorPoolSize, 2> sizes = {
      vk::DescriptorPoolSize(vk::DescriptorType::eStorageBuffer, 5),
      vk::DescriptorPoolSize(vk::DescriptorType::eCombinedImageSampler, 2)};
  pool = vk::raii::DescriptorPool(
      ctx.device, vk::DescriptorPoolCreateInfo(vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet, 2, sizes));
  const std::array<vk::DescriptorSetLayout, 2> set_layouts = {*layouts.frame, *layouts.composite_set};
  vk::raii::DescriptorSets sets(ctx.device, vk::DescriptorSetAllocateInfo(*pool, set_layouts));
  frame_set = std::move(sets[0]);
  composite_set = std::move(sets[1]);

  const vk::DescriptorBufferInfo counts(*oit_counts.buffer, 0, VK_WHOLE_SIZE);
  const vk::DescriptorBufferInfo fragments(*oit_fragments.buffer, 0, VK_WHOLE_SIZE);
  const vk::DescriptorBufferInfo overflow(*oit_overflow.buffer, 0, VK_WHOLE_SIZE);
  const vk::DescriptorImageInfo opaque(*nearest, *color.view, vk::ImageLayout::eShaderReadOnlyOptimal);
  const vk::DescriptorImageInfo opaque_depth(*nearest, *depth.view, vk::ImageLayout::eDepthStencilReadOnlyOptimal);
  const auto storage = vk::DescriptorType::eStorageBuffer;
  const std::array<vk::WriteDescriptorSet, 7> writes = {
      vk::WriteDescriptorSet(*frame_set, 0, 0, storage, {}, counts),
      vk::WriteDescriptorSet(*frame_set, 1, 0, storage, {}, fragments),
      vk::WriteDescriptorSet(*frame_set, 2, 0, storage, {}, overflow),
      vk::WriteDescriptorSet(*frame_set, 3, 0, vk::DescriptorType::eCombinedImageSampler, opaque_depth),
      vk::WriteDescriptorSet(*composite_set, 0, 0, vk::DescriptorType::eCombinedImageSampler, opaque),
      vk::WriteDescriptorSet(*composite_set, 1, 0, storage, {}, counts),
      vk::WriteDescriptorSet(*composite_set, 2, 0, storage, {}, fragments)};
  ctx.device.updateDescriptorSets(writes, {});
}

OffscreenOutput::OffscreenOutput(const VulkanContext& ctx, vk::Extent2D extent, const vk::raii::RenderPass& pass) {
  image = create_image(ctx, {extent, vk::Format::eR8G8B8A8Unorm,
                             vk::ImageUsageFlagBits::eColorAttachment | vk::ImageUsageFlagBits::eTransferSrc});
  const vk::ImageView view = *image.view;
  framebuffer =
      vk::raii::Framebuffer(ctx.device, vk::FramebufferCreateInfo({}, *pass, view, extent.width, extent.height, 1));
  readback =
      create_buffer(ctx, vk::DeviceSize(extent.width) * extent.height * 4, vk::BufferUsageFlagBits::eTransferDst, true);
}

}  // namespace render
