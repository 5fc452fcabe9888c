// The images and buffers one frame is drawn into before the output pass: the (multisampled)
// opaque colour and depth, their single-sample resolves, and the k-buffer of translucent
// fragments; plus the descriptor sets that expose them to the mesh and composite pipelines.
// Shared by the offscreen and swapchain paths. Internal to render/.
#pragma once

#include "render/gpu_resources.hpp"
#include "render/pipelines.hpp"

namespace render {

class FrameTarget {
 public:
  FrameTarget(const VulkanContext& ctx, const PipelineLayouts& layouts, vk::Extent2D extent,
              vk::SampleCountFlagBits samples, vk::Format depth_format, std::uint32_t oit_layers);

  vk::Extent2D extent;
  vk::SampleCountFlagBits samples;
  std::uint32_t oit_layers;  // may be fewer than asked when the buffer would exceed device limits

  GpuImage color_ms, depth_ms;  // only when samples > 1
  GpuImage color, depth;        // single-sampled: resolve targets, or the attachments themselves
  Buffer oit_counts, oit_fragments;
  Buffer oit_overflow;  // host-visible: fragments dropped because a pixel's slots were full

  vk::raii::Sampler nearest{nullptr};
  vk::raii::DescriptorPool pool{nullptr};
  vk::raii::DescriptorSet frame_set{nullptr};      // mesh pipelines, set 0
  vk::raii::DescriptorSet composite_set{nullptr};  // composite pipeline, set 0

  bool multisampled() const { return samples != vk::SampleCountFlagBits::e1; }
};

// The single-sampled 8-bit image an offscreen frame ends in, and the host buffer it is copied to.
struct OffscreenOutput {
  OffscreenOutput(const VulkanContext& ctx, vk::Extent2D extent, const vk::raii::RenderPass& pass);
  GpuImage image;
  vk::raii::Framebuffer framebuffer{nullptr};
  Buffer readback;
};

}  // namespace render
