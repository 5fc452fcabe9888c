#include "render/descriptor_writer.hpp"

#include <map>
#include <stdexcept>

namespace render {
namespace {

bool is_image(vk::DescriptorType type) {
  return type == vk::DescriptorType::eCombinedImageSampler || type == vk::DescriptorType::eSampledImage ||
         type == vk::DescriptorType::eStorageImage;
}

}  // namespace

vk::raii::DescriptorSetLayout create_set_layout(const VulkanContext& ctx, SetBindings bindings) {
  std::vector<vk::DescriptorSetLayoutBinding> b;
  for (std::size_t i = 0; i < bindings.size(); ++i)
    b.push_back({.binding = std::uint32_t(i),
                 .descriptorType = bindings[i].type,
                 .descriptorCount = 1,
                 .stageFlags = bindings[i].stages});
  return vk::raii::DescriptorSetLayout(
      ctx.device, vk::DescriptorSetLayoutCreateInfo{.bindingCount = std::uint32_t(b.size()), .pBindings = b.data()});
}

vk::raii::DescriptorPool create_descriptor_pool(const VulkanContext& ctx, std::initializer_list<SetBindings> sets,
                                                std::uint32_t copies) {
  std::map<vk::DescriptorType, std::uint32_t> counts;
  for (SetBindings set : sets)
    for (const DescriptorBinding& b : set) counts[b.type] += copies;
  std::vector<vk::DescriptorPoolSize> sizes;
  for (const auto& [type, count] : counts) sizes.push_back({.type = type, .descriptorCount = count});
  return vk::raii::DescriptorPool(
      ctx.device, vk::DescriptorPoolCreateInfo{.flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
                                               .maxSets = std::uint32_t(sets.size()) * copies,
                                               .poolSizeCount = std::uint32_t(sizes.size()),
                                               .pPoolSizes = sizes.data()});
}

vk::raii::DescriptorSet allocate_set(const VulkanContext& ctx, const vk::raii::DescriptorPool& pool,
                                     const vk::raii::DescriptorSetLayout& layout) {
  const vk::DescriptorSetLayout raw = *layout;
  vk::raii::DescriptorSets sets(
      ctx.device, vk::DescriptorSetAllocateInfo{.descriptorPool = *pool, .descriptorSetCount = 1, .pSetLayouts = &raw});
  return std::move(sets.front());
}

DescriptorWriter::DescriptorWriter(SetBindings bindings, vk::DescriptorSet set) : bindings_(bindings), set_(set) {}

vk::WriteDescriptorSet& DescriptorWriter::next(bool image) {
  const std::size_t binding = writes_.size();
  if (binding >= bindings_.size()) throw std::logic_error("DescriptorWriter: more descriptors than bindings");
  const vk::DescriptorType type = bindings_[binding].type;
  if (is_image(type) != image)
    throw std::logic_error("DescriptorWriter: binding " + std::to_string(binding) + " is " + vk::to_string(type));
  return writes_.emplace_back(vk::WriteDescriptorSet{
      .dstSet = set_, .dstBinding = std::uint32_t(binding), .descriptorCount = 1, .descriptorType = type});
}

DescriptorWriter& DescriptorWriter::image(vk::Sampler sampler, vk::ImageView view, vk::ImageLayout layout) {
  next(true).pImageInfo =
      &images_.emplace_back(vk::DescriptorImageInfo{.sampler = sampler, .imageView = view, .imageLayout = layout});
  return *this;
}

DescriptorWriter& DescriptorWriter::buffer(vk::Buffer buffer, vk::DeviceSize range, vk::DeviceSize offset) {
  next(false).pBufferInfo =
      &buffers_.emplace_back(vk::DescriptorBufferInfo{.buffer = buffer, .offset = offset, .range = range});
  return *this;
}

void DescriptorWriter::update(const VulkanContext& ctx) const {
  if (writes_.size() != bindings_.size())
    throw std::logic_error("DescriptorWriter: " + std::to_string(writes_.size()) + " of " +
                           std::to_string(bindings_.size()) + " bindings written");
  ctx.device.updateDescriptorSets(writes_, {});
}

}  // namespace render
