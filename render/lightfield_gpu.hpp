// A light field on the GPU: the slabs' samples as one 2-D array texture (camera layers, tiled
// several to an array layer when there are more layers than the device allows), their depths as a
// second one laid out the same way, and the slab table (a uniform buffer) that
// glsl/include/lightfield_lookup.glsl reads. Internal to render/.
#pragma once

#include "render/gpu_resources.hpp"

#include "lightfield/container.hpp"

#include <vulkan/vulkan_raii.hpp>

namespace render {

// Camera layers of one kind of sample (values or depths) as a 2-D array texture.
struct LayeredImage {
  vk::raii::Image image{nullptr};
  vk::raii::DeviceMemory memory{nullptr};
  vk::raii::ImageView view{nullptr};  // VK_IMAGE_VIEW_TYPE_2D_ARRAY
};

struct LightFieldGpu {
  LayeredImage values;                        // rgba16f, rgba32f, BC1 or BC3 (sRGB), as stored
  LayeredImage depths;                        // r16f, or BC4 with block-compressed values
  vk::raii::Sampler values_sampler{nullptr};  // bilinear, clamp to edge, no mips (the depths' too: gathered)
  Buffer table;                               // uniform: 2 + 7 * 6 vec4s
  std::uint32_t array_layers = 0;
  std::uint32_t tiles_x = 1, tiles_y = 1;  // camera layers per array layer: tiles_x * tiles_y
};

// Uploads the value and depth regions of a validated container (the blob as stored).
// Throws std::runtime_error when the device cannot hold or filter it. max_array_layers > 0 lowers
// the device's limit (tests of the tiled layout).
LightFieldGpu upload_lightfield(const VulkanContext& ctx, const lightfield::LightFieldFile& file,
                                std::uint32_t max_array_layers = 0);

}  // namespace render
