// Buffers, images, samplers and uploads. One allocation per resource: the renderer holds a few
// dozen resources, far below any allocation limit, so no sub-allocator is needed. Internal to
// render/.
#pragma once

#include "render/gltf_model.hpp"
#include "render/image.hpp"
#include "render/vulkan_context.hpp"

#include <vulkan/vulkan_raii.hpp>

namespace render {

struct Buffer {
  vk::raii::Buffer buffer{nullptr};
  vk::raii::DeviceMemory memory{nullptr};
  vk::DeviceSize size = 0;
  void* mapped = nullptr;  // host-visible buffers stay mapped
};

// A host-visible buffer is host-coherent and mapped; a device-local one is neither.
Buffer create_buffer(const VulkanContext& ctx, vk::DeviceSize size, vk::BufferUsageFlags usage, bool host_visible);

// A device-local buffer filled with `bytes` through a staging buffer.
Buffer upload_buffer(const VulkanContext& ctx, const void* bytes, vk::DeviceSize size, vk::BufferUsageFlags usage);

struct GpuImage {
  vk::raii::Image image{nullptr};
  vk::raii::DeviceMemory memory{nullptr};
  vk::raii::ImageView view{nullptr};
  vk::Format format = vk::Format::eUndefined;
  vk::Extent2D extent;
  std::uint32_t mip_levels = 1;
  vk::SampleCountFlagBits samples = vk::SampleCountFlagBits::e1;
  vk::ImageAspectFlags aspect = vk::ImageAspectFlagBits::eColor;
};

struct ImageDesc {
  vk::Extent2D extent;
  vk::Format format;
  vk::ImageUsageFlags usage;
  std::uint32_t mip_levels = 1;
  vk::SampleCountFlagBits samples = vk::SampleCountFlagBits::e1;
  vk::ImageAspectFlags aspect = vk::ImageAspectFlagBits::eColor;
};

GpuImage create_image(const VulkanContext& ctx, const ImageDesc& desc);

// A sampled texture with the given mip chain (level 0 first), left in SHADER_READ_ONLY_OPTIMAL.
// Supported formats: R8G8B8A8 (UNORM/SRGB; values in [0, 1] are quantised), R16G16B16A16_SFLOAT,
// R32_SFLOAT (one channel). The images must have as many channels as the format.
GpuImage upload_texture(const VulkanContext& ctx, const std::vector<Image>& levels, vk::Format format);

vk::raii::Sampler create_sampler(const VulkanContext& ctx, const Sampler& desc);

// One layout transition of a whole image (every mip level and array layer) with its
// synchronisation (synchronization2).
void image_barrier(const vk::raii::CommandBuffer& cmd, vk::Image image, vk::ImageAspectFlags aspect,
                   vk::ImageLayout from, vk::ImageLayout to, vk::PipelineStageFlags2 src_stage,
                   vk::AccessFlags2 src_access, vk::PipelineStageFlags2 dst_stage, vk::AccessFlags2 dst_access);

// A global memory barrier (buffers).
void memory_barrier(const vk::raii::CommandBuffer& cmd, vk::PipelineStageFlags2 src_stage, vk::AccessFlags2 src_access,
                    vk::PipelineStageFlags2 dst_stage, vk::AccessFlags2 dst_access);

}  // namespace render
