#include "render/gpu_resources.hpp"

#include <Imath/half.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace render {

Buffer create_buffer(const VulkanContext& ctx, vk::DeviceSize size, vk::BufferUsageFlags usage, bool host_visible) {
  Buffer b;
  b.size = size;
  b.buffer = vk::raii::Buffer(ctx.device, vk::BufferCreateInfo{.size = size, .usage = usage});
  const vk::MemoryRequirements req = b.buffer.getMemoryRequirements();
  const vk::MemoryPropertyFlags props =
      host_visible ? vk::MemoryPropertyFlagBits::eHostVisible | vk::MemoryPropertyFlagBits::eHostCoherent
                   : vk::MemoryPropertyFlagBits::eDeviceLocal;
  b.memory = vk::raii::DeviceMemory(
      ctx.device, vk::MemoryAllocateInfo{.allocationSize = req.size,
                                         .memoryTypeIndex = ctx.memory_type(req.memoryTypeBits, props)});
  b.buffer.bindMemory(*b.memory, 0);
  if (host_visible) b.mapped = b.memory.mapMemory(0, VK_WHOLE_SIZE);
  return b;
}

Buffer upload_buffer(const VulkanContext& ctx, const void* bytes, vk::DeviceSize size, vk::BufferUsageFlags usage) {
  Buffer staging = create_buffer(ctx, size, vk::BufferUsageFlagBits::eTransferSrc, true);
  std::memcpy(staging.mapped, bytes, size);
  Buffer b = create_buffer(ctx, size, usage | vk::BufferUsageFlagBits::eTransferDst, false);
  ctx.run_once([&](const vk::raii::CommandBuffer& cmd) {
    cmd.copyBuffer(*staging.buffer, *b.buffer, vk::BufferCopy{.srcOffset = 0, .dstOffset = 0, .size = size});
  });
  return b;
}

GpuImage create_image(const VulkanContext& ctx, const ImageDesc& d) {
  GpuImage img;
  img.format = d.format;
  img.extent = d.extent;
  img.mip_levels = d.mip_levels;
  img.samples = d.samples;
  img.aspect = d.aspect;
  img.image = vk::raii::Image(ctx.device, vk::ImageCreateInfo{.imageType = vk::ImageType::e2D,
                                                              .format = d.format,
                                                              .extent = {d.extent.width, d.extent.height, 1},
                                                              .mipLevels = d.mip_levels,
                                                              .arrayLayers = 1,
                                                              .samples = d.samples,
                                                              .tiling = vk::ImageTiling::eOptimal,
                                                              .usage = d.usage,
                                                              .sharingMode = vk::SharingMode::eExclusive});
  const vk::MemoryRequirements req = img.image.getMemoryRequirements();
  img.memory = vk::raii::DeviceMemory(
      ctx.device, vk::MemoryAllocateInfo{.allocationSize = req.size,
                                         .memoryTypeIndex = ctx.memory_type(req.memoryTypeBits,
                                                                            vk::MemoryPropertyFlagBits::eDeviceLocal)});
  img.image.bindMemory(*img.memory, 0);
  img.view = vk::raii::ImageView(ctx.device, vk::ImageViewCreateInfo{.image = *img.image,
                                                                     .viewType = vk::ImageViewType::e2D,
                                                                     .format = d.format,
                                                                     .subresourceRange = {.aspectMask = d.aspect,
                                                                                          .baseMipLevel = 0,
                                                                                          .levelCount = d.mip_levels,
                                                                                          .baseArrayLayer = 0,
                                                                                          .layerCount = 1}});
  return img;
}

namespace {

std::size_t texel_bytes(vk::Format format) {
  switch (format) {
    case vk::Format::eR8G8B8A8Unorm:
    case vk::Format::eR8G8B8A8Srgb:
      return 4;
    case vk::Format::eR16G16B16A16Sfloat:
      return 8;
    case vk::Format::eR32Sfloat:
      return 4;
    default:
      throw std::logic_error("upload_texture: unsupported format");
  }
}

void convert_level(const Image& src, vk::Format format, unsigned char* dst) {
  const std::size_t n = std::size_t(src.width) * src.height * src.channels;
  switch (format) {
    case vk::Format::eR8G8B8A8Unorm:
    case vk::Format::eR8G8B8A8Srgb:
      for (std::size_t i = 0; i < n; ++i)
        dst[i] = static_cast<unsigned char>(std::lround(std::clamp(src.pixels[i], 0.0f, 1.0f) * 255.0f));
      break;
    case vk::Format::eR16G16B16A16Sfloat: {
      auto* h = reinterpret_cast<std::uint16_t*>(dst);
      for (std::size_t i = 0; i < n; ++i) h[i] = Imath::half(src.pixels[i]).bits();  // round to nearest
      break;
    }
    case vk::Format::eR32Sfloat:
      std::memcpy(dst, src.pixels.data(), n * sizeof(float));
      break;
    default:
      throw std::logic_error("upload_texture: unsupported format");
  }
}

int format_channels(vk::Format format) { return format == vk::Format::eR32Sfloat ? 1 : 4; }

}  // namespace

GpuImage upload_texture(const VulkanContext& ctx, const std::vector<Image>& levels, vk::Format format) {
  if (levels.empty() || levels[0].empty()) throw std::logic_error("upload_texture: no pixels");
  const std::size_t bytes_per_texel = texel_bytes(format);
  std::vector<vk::DeviceSize> offsets;
  vk::DeviceSize total = 0;
  for (const Image& l : levels) {
    if (l.channels != format_channels(format)) throw std::logic_error("upload_texture: channel count mismatch");
    offsets.push_back(total);
    total += (vk::DeviceSize(l.width) * l.height * bytes_per_texel + 15) & ~vk::DeviceSize(15);
  }
  Buffer staging = create_buffer(ctx, total, vk::BufferUsageFlagBits::eTransferSrc, true);
  for (std::size_t i = 0; i < levels.size(); ++i)
    convert_level(levels[i], format, static_cast<unsigned char*>(staging.mapped) + offsets[i]);

  GpuImage img = create_image(
      ctx, {vk::Extent2D{std::uint32_t(levels[0].width), std::uint32_t(levels[0].height)}, format,
            vk::ImageUsageFlagBits::eSampled | vk::ImageUsageFlagBits::eTransferDst, std::uint32_t(levels.size())});
  ctx.run_once([&](const vk::raii::CommandBuffer& cmd) {
    image_barrier(cmd, *img.image, img.aspect, vk::ImageLayout::eUndefined, vk::ImageLayout::eTransferDstOptimal,
                  vk::PipelineStageFlagBits2::eNone, vk::AccessFlagBits2::eNone, vk::PipelineStageFlagBits2::eCopy,
                  vk::AccessFlagBits2::eTransferWrite);
    std::vector<vk::BufferImageCopy> copies;
    for (std::size_t i = 0; i < levels.size(); ++i)
      copies.push_back(vk::BufferImageCopy{
          .bufferOffset = offsets[i],
          .imageSubresource =
              {.aspectMask = img.aspect, .mipLevel = std::uint32_t(i), .baseArrayLayer = 0, .layerCount = 1},
          .imageExtent = {std::uint32_t(levels[i].width), std::uint32_t(levels[i].height), 1}});
    cmd.copyBufferToImage(*staging.buffer, *img.image, vk::ImageLayout::eTransferDstOptimal, copies);
    image_barrier(cmd, *img.image, img.aspect, vk::ImageLayout::eTransferDstOptimal,
                  vk::ImageLayout::eShaderReadOnlyOptimal, vk::PipelineStageFlagBits2::eCopy,
                  vk::AccessFlagBits2::eTransferWrite, vk::PipelineStageFlagBits2::eFragmentShader,
                  vk::AccessFlagBits2::eShaderSampledRead);
  });
  return img;
}

vk::raii::Sampler create_sampler(const VulkanContext& ctx, const Sampler& s) {
  auto filter = [](Filter f) { return f == Filter::Nearest ? vk::Filter::eNearest : vk::Filter::eLinear; };
  auto wrap = [](Wrap w) {
    switch (w) {
      case Wrap::ClampToEdge:
        return vk::SamplerAddressMode::eClampToEdge;
      case Wrap::MirroredRepeat:
        return vk::SamplerAddressMode::eMirroredRepeat;
      default:
        return vk::SamplerAddressMode::eRepeat;
    }
  };
  const vk::SamplerCreateInfo info{
      .magFilter = filter(s.mag),
      .minFilter = filter(s.min),
      .mipmapMode = s.mip == MipFilter::Nearest ? vk::SamplerMipmapMode::eNearest : vk::SamplerMipmapMode::eLinear,
      .addressModeU = wrap(s.wrap_s),
      .addressModeV = wrap(s.wrap_t),
      .addressModeW = vk::SamplerAddressMode::eRepeat,
      .minLod = 0.0f,
      // No mipmapping: the conventional maxLod of 0.25 keeps sampling on level 0 (with the
      // magnification/minification switch still working), as OpenGL's non-mipmapped filters do.
      .maxLod = s.mip == MipFilter::None ? 0.25f : VK_LOD_CLAMP_NONE};
  return vk::raii::Sampler(ctx.device, info);
}

void image_barrier(const vk::raii::CommandBuffer& cmd, vk::Image image, vk::ImageAspectFlags aspect,
                   vk::ImageLayout from, vk::ImageLayout to, vk::PipelineStageFlags2 src_stage,
                   vk::AccessFlags2 src_access, vk::PipelineStageFlags2 dst_stage, vk::AccessFlags2 dst_access) {
  const vk::ImageMemoryBarrier2 b{.srcStageMask = src_stage,
                                  .srcAccessMask = src_access,
                                  .dstStageMask = dst_stage,
                                  .dstAccessMask = dst_access,
                                  .oldLayout = from,
                                  .newLayout = to,
                                  .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                  .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                  .image = image,
                                  .subresourceRange = {.aspectMask = aspect,
                                                       .baseMipLevel = 0,
                                                       .levelCount = VK_REMAINING_MIP_LEVELS,
                                                       .baseArrayLayer = 0,
                                                       .layerCount = VK_REMAINING_ARRAY_LAYERS}};
  cmd.pipelineBarrier2(vk::DependencyInfo{.imageMemoryBarrierCount = 1, .pImageMemoryBarriers = &b});
}

void memory_barrier(const vk::raii::CommandBuffer& cmd, vk::PipelineStageFlags2 src_stage, vk::AccessFlags2 src_access,
                    vk::PipelineStageFlags2 dst_stage, vk::AccessFlags2 dst_access) {
  const vk::MemoryBarrier2 b{
      .srcStageMask = src_stage, .srcAccessMask = src_access, .dstStageMask = dst_stage, .dstAccessMask = dst_access};
  cmd.pipelineBarrier2(vk::DependencyInfo{.memoryBarrierCount = 1, .pMemoryBarriers = &b});
}

}  // namespace render
