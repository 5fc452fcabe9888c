// Descriptor sets from one list of bindings: the list (binding i is the list's entry i) gives the
// set layout, the pool sizes and the order of the writes, so that none of the three is kept by
// hand. Internal to render/.
#pragma once

#include "render/vulkan_context.hpp"

#include <vulkan/vulkan_raii.hpp>

#include <deque>
#include <initializer_list>
#include <span>
#include <vector>

namespace render {

struct DescriptorBinding {
  vk::DescriptorType type;
  vk::ShaderStageFlags stages;
};

// A set's bindings, numbered from 0 in order.
using SetBindings = std::span<const DescriptorBinding>;

vk::raii::DescriptorSetLayout create_set_layout(const VulkanContext& ctx, SetBindings bindings);

// A pool that holds `copies` sets of each of `sets` (sets may be freed).
vk::raii::DescriptorPool create_descriptor_pool(const VulkanContext& ctx, std::initializer_list<SetBindings> sets,
                                                std::uint32_t copies = 1);

vk::raii::DescriptorSet allocate_set(const VulkanContext& ctx, const vk::raii::DescriptorPool& pool,
                                     const vk::raii::DescriptorSetLayout& layout);

// Writes a set's descriptors in binding order: each image() or buffer() call fills the next
// binding of the list, which must be of that kind; update() checks that every binding got one.
class DescriptorWriter {
 public:
  DescriptorWriter(SetBindings bindings, vk::DescriptorSet set);

  DescriptorWriter& image(vk::Sampler sampler, vk::ImageView view,
                          vk::ImageLayout layout = vk::ImageLayout::eShaderReadOnlyOptimal);
  DescriptorWriter& buffer(vk::Buffer buffer, vk::DeviceSize range = VK_WHOLE_SIZE, vk::DeviceSize offset = 0);

  void update(const VulkanContext& ctx) const;

 private:
  vk::WriteDescriptorSet& next(bool image);

  SetBindings bindings_;
  vk::DescriptorSet set_;
  std::deque<vk::DescriptorImageInfo> images_;  // deques: the writes point into them
  std::deque<vk::DescriptorBufferInfo> buffers_;
  std::vector<vk::WriteDescriptorSet> writes_;
};

}  // namespace render
