#include "lightfield_probe.hpp"

#include "render/lightfield_gpu.hpp"

#include "glsl/spirv.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <span>
#include <stdexcept>

namespace render {

LightFieldProbeResult probe_lightfield_lookups(const lightfield::LightFieldFile& file,
                                               const std::vector<glm::vec3>& origins,
                                               const std::vector<glm::vec3>& directions,
                                               const LightFieldProbeOptions& options) {
  if (origins.size() != directions.size())
    throw std::invalid_argument("probe_lightfield_lookups: one direction per origin");
  LightFieldProbeResult result;
  ContextOptions co;
  co.validation = options.validation;
  co.device_filter = options.device_filter;
  VulkanContext ctx(co);
  result.device = ctx.properties.deviceName.data();
  {
    const LightFieldGpu gpu = upload_lightfield(ctx, file, options.max_array_layers);
    result.tiles_per_layer = gpu.tiles_x * gpu.tiles_y;
    const std::size_t n = origins.size();
    Buffer rays = create_buffer(ctx, std::max<std::size_t>(1, 2 * n) * sizeof(glm::vec4),
                                vk::BufferUsageFlagBits::eStorageBuffer, true);
    Buffer out = create_buffer(ctx, std::max<std::size_t>(1, n) * sizeof(glm::vec4),
                               vk::BufferUsageFlagBits::eStorageBuffer, true);
    auto* r = static_cast<glm::vec4*>(rays.mapped);
    for (std::size_t i = 0; i < n; ++i) {
      r[2 * i] = glm::vec4(origins[i], 1.0f);
      r[2 * i + 1] = glm::vec4(directions[i], 0.0f);
    }
    const auto comp = vk::ShaderStageFlagBits::eCompute;
    const auto sampled = vk::DescriptorType::eCombinedImageSampler;
    const auto storage = vk::DescriptorType::eStorageBuffer;
    auto binding = [&](std::uint32_t index, vk::DescriptorType type) {
      return vk::DescriptorSetLayoutBinding{
          .binding = index, .descriptorType = type, .descriptorCount = 1, .stageFlags = comp};
    };
    const std::array<vk::DescriptorSetLayoutBinding, 4> bindings = {binding(0, sampled), binding(1, sampled),
                                                                    binding(2, storage), binding(3, storage)};
    const vk::raii::DescriptorSetLayout set_layout(
        ctx.device, vk::DescriptorSetLayoutCreateInfo{.bindingCount = std::uint32_t(bindings.size()),
                                                      .pBindings = bindings.data()});
    const vk::PushConstantRange push{.stageFlags = comp, .offset = 0, .size = sizeof(std::uint32_t)};
    const vk::DescriptorSetLayout raw_layout = *set_layout;
    const vk::raii::PipelineLayout layout(ctx.device, vk::PipelineLayoutCreateInfo{.setLayoutCount = 1,
                                                                                   .pSetLayouts = &raw_layout,
                                                                                   .pushConstantRangeCount = 1,
                                                                                   .pPushConstantRanges = &push});
    const std::span<const std::uint32_t> words = glsl::check_spirv("lightfield_probe.comp");
    const vk::raii::ShaderModule module(
        ctx.device,
        vk::ShaderModuleCreateInfo{.codeSize = words.size() * sizeof(std::uint32_t), .pCode = words.data()});
    const vk::raii::Pipeline pipeline(
        ctx.device, nullptr,
        vk::ComputePipelineCreateInfo{.stage = {.stage = comp, .module = *module, .pName = "main"}, .layout = *layout});
    const std::array<vk::DescriptorPoolSize, 2> sizes = {vk::DescriptorPoolSize{.type = sampled, .descriptorCount = 2},
                                                         vk::DescriptorPoolSize{.type = storage, .descriptorCount = 2}};
    const vk::raii::DescriptorPool pool(
        ctx.device, vk::DescriptorPoolCreateInfo{.flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
                                                 .maxSets = 1,
                                                 .poolSizeCount = std::uint32_t(sizes.size()),
                                                 .pPoolSizes = sizes.data()});
    vk::raii::DescriptorSets sets(
        ctx.device,
        vk::DescriptorSetAllocateInfo{.descriptorPool = *pool, .descriptorSetCount = 1, .pSetLayouts = &raw_layout});
    const vk::raii::DescriptorSet& set = sets.front();
    const vk::DescriptorImageInfo images[2] = {
        vk::DescriptorImageInfo{.sampler = *gpu.values_sampler,
                                .imageView = *gpu.values_view,
                                .imageLayout = vk::ImageLayout::eShaderReadOnlyOptimal},
        vk::DescriptorImageInfo{.sampler = *gpu.table_sampler,
                                .imageView = *gpu.table.view,
                                .imageLayout = vk::ImageLayout::eShaderReadOnlyOptimal}};
    const vk::DescriptorBufferInfo buffers[2] = {
        vk::DescriptorBufferInfo{.buffer = *rays.buffer, .offset = 0, .range = VK_WHOLE_SIZE},
        vk::DescriptorBufferInfo{.buffer = *out.buffer, .offset = 0, .range = VK_WHOLE_SIZE}};
    auto image_write = [&](std::uint32_t index, const vk::DescriptorImageInfo& info) {
      return vk::WriteDescriptorSet{
          .dstSet = *set, .dstBinding = index, .descriptorCount = 1, .descriptorType = sampled, .pImageInfo = &info};
    };
    auto buffer_write = [&](std::uint32_t index, const vk::DescriptorBufferInfo& info) {
      return vk::WriteDescriptorSet{
          .dstSet = *set, .dstBinding = index, .descriptorCount = 1, .descriptorType = storage, .pBufferInfo = &info};
    };
    const std::array<vk::WriteDescriptorSet, 4> writes = {image_write(0, images[0]), image_write(1, images[1]),
                                                          buffer_write(2, buffers[0]), buffer_write(3, buffers[1])};
    ctx.device.updateDescriptorSets(writes, {});
    const std::uint32_t count = std::uint32_t(n);
    ctx.run_once([&](const vk::raii::CommandBuffer& cmd) {
      cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *pipeline);
      cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *layout, 0, *set, {});
      cmd.pushConstants<std::uint32_t>(*layout, comp, 0, count);
      cmd.dispatch((count + 63) / 64, 1, 1);
      memory_barrier(cmd, vk::PipelineStageFlagBits2::eComputeShader, vk::AccessFlagBits2::eShaderStorageWrite,
                     vk::PipelineStageFlagBits2::eHost, vk::AccessFlagBits2::eHostRead);
    });
    result.values.resize(n);
    std::memcpy(result.values.data(), out.mapped, n * sizeof(glm::vec4));
  }
  ctx.device.waitIdle();
  result.validation_messages = ctx.message_count();
  return result;
}

}  // namespace render
