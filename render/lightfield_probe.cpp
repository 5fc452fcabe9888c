#include "render/lightfield_probe.hpp"

#include "render/lightfield_gpu.hpp"

#include "glsl/spirv.hpp"

#include <cstring>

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
    const std::array<vk::DescriptorSetLayoutBinding, 4> bindings = {
        vk::DescriptorSetLayoutBinding(0, vk::DescriptorType::eCombinedImageSampler, 1, comp),
        vk::DescriptorSetLayoutBinding(1, vk::DescriptorType::eCombinedImageSampler, 1, comp),
        vk::DescriptorSetLayoutBinding(2, vk::DescriptorType::eStorageBuffer, 1, comp),
        vk::DescriptorSetLayoutBinding(3, vk::DescriptorType::eStorageBuffer, 1, comp)};
    const vk::raii::DescriptorSetLayout set_layout(ctx.device, vk::DescriptorSetLayoutCreateInfo({}, bindings));
    const vk::PushConstantRange push(comp, 0, sizeof(std::uint32_t));
    const vk::DescriptorSetLayout raw_layout = *set_layout;
    const vk::raii::PipelineLayout layout(ctx.device, vk::PipelineLayoutCreateInfo({}, raw_layout, push));
    const std::span<const std::uint32_t> words = glsl::spirv("lightfield_probe.comp");
    const vk::raii::ShaderModule module(
        ctx.device, vk::ShaderModuleCreateInfo({}, words.size() * sizeof(std::uint32_t), words.data()));
    const vk::raii::Pipeline pipeline(
        ctx.device, nullptr,
        vk::ComputePipelineCreateInfo({}, vk::PipelineShaderStageCreateInfo({}, comp, *module, "main"), *layout));
    const std::array<vk::DescriptorPoolSize, 2> sizes = {
        vk::DescriptorPoolSize(vk::DescriptorType::eCombinedImageSampler, 2),
        vk::DescriptorPoolSize(vk::DescriptorType::eStorageBuffer, 2)};
    const vk::raii::DescriptorPool pool(
        ctx.device, vk::DescriptorPoolCreateInfo(vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet, 1, sizes));
    vk::raii::DescriptorSets sets(ctx.device, vk::DescriptorSetAllocateInfo(*pool, raw_layout));
    const vk::raii::DescriptorSet& set = sets.front();
    const vk::DescriptorImageInfo images[2] = {
        vk::DescriptorImageInfo(*gpu.values_sampler, *gpu.values_view, vk::ImageLayout::eShaderReadOnlyOptimal),
        vk::DescriptorImageInfo(*gpu.table_sampler, *gpu.table.view, vk::ImageLayout::eShaderReadOnlyOptimal)};
    const vk::DescriptorBufferInfo buffers[2] = {vk::DescriptorBufferInfo(*rays.buffer, 0, VK_WHOLE_SIZE),
                                                 vk::DescriptorBufferInfo(*out.buffer, 0, VK_WHOLE_SIZE)};
    const std::array<vk::WriteDescriptorSet, 4> writes = {
        vk::WriteDescriptorSet(*set, 0, 0, vk::DescriptorType::eCombinedImageSampler, images[0]),
        vk::WriteDescriptorSet(*set, 1, 0, vk::DescriptorType::eCombinedImageSampler, images[1]),
        vk::WriteDescriptorSet(*set, 2, 0, vk::DescriptorType::eStorageBuffer, {}, buffers[0]),
        vk::WriteDescriptorSet(*set, 3, 0, vk::DescriptorType::eStorageBuffer, {}, buffers[1])};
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
