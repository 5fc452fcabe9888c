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

  pool = create_descriptor_pool(ctx, {set_bindings::kFrame, set_bindings::kComposite});
  frame_set = allocate_set(ctx, pool, layouts.frame);
  composite_set = allocate_set(ctx, pool, layouts.composite_set);
  DescriptorWriter(set_bindings::kFrame, *frame_set)
      .buffer(*oit_counts.buffer)
      .buffer(*oit_fragments.buffer)
      .buffer(*oit_overflow.buffer)
      .image(*nearest, *depth.view, vk::ImageLayout::eDepthStencilReadOnlyOptimal)
      .update(ctx);
  DescriptorWriter(set_bindings::kComposite, *composite_set)
      .image(*nearest, *color.view)
      .buffer(*oit_counts.buffer)
      .buffer(*oit_fragments.buffer)
      .update(ctx);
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
